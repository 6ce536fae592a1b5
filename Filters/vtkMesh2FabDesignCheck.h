/**
 * @class   vtkMesh2FabDesignCheck
 * @brief   does a stage's result keep the design of the model it was given, and can it be built?
 *
 * Beyond the paper. Measures a Mesh2Fab stage's output (input port 0) against
 * the model given to the pipeline (input port 1, analysed: the output of
 * vtkMesh2FabPartAnalysis) and passes or fails eight checks:
 * - shape: the two-sided 95th-percentile surface distance over the input's
 *   ModelScale (DesignHD95) at most HD95Limit;
 * - box: the output's axis-aligned box over the input's per axis
 *   (DesignBoxRatio) within BoxTolerance of 1;
 * - floor: how far the output reaches below the input's lowest point along
 *   the up direction over the height (DesignFloorDepth) at most FloorTolerance,
 *   and the output standing on every foot of the input (its parts on its
 *   floor, where they stood): the highest of the feet it does not stand on,
 *   above its floor over the height (DesignFeetLift), and their number
 *   (DesignLiftedFeet), zero;
 * - floating: no more parts apart from the main structure than the input had;
 * - interference: the exact intersection volume of every pair of touching
 *   closed parts (CGAL) over the smaller part's (ContactInterference) at most
 *   InterferenceLimit;
 * - collision: no pair of closed parts that do not touch in the design (two
 *   dowels in one leg, two tenons meeting in it) overlapping by more than
 *   InterferenceLimit (DesignCollidingPairs);
 * - closed: every part a closed, manifold, non-self-intersecting solid;
 * - stock: every part's section within a form of its material in the stock
 *   table (Data/stock.json, or StockFile).
 *
 * Output: input 0 with the figures as field data (Design*, PartSectionMm,
 * PartStockForm, PartClosed, PartFloating, ContactInterference; DesignChecks
 * names the checks and DesignCheckPassed says which passed) and a warning per
 * failed check. A failed check is a result, not an error: the request succeeds.
 */
#ifndef vtkMesh2FabDesignCheck_h
#define vtkMesh2FabDesignCheck_h

#include "mesh2fabFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class MESH2FABFILTERS_EXPORT vtkMesh2FabDesignCheck : public vtkPolyDataAlgorithm
{
public:
  static vtkMesh2FabDesignCheck* New();
  vtkTypeMacro(vtkMesh2FabDesignCheck, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The original model (analysed), on input port 1. */
  void SetOriginalConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /** Largest hd95, as a fraction of the input's ModelScale (default 0.05). */
  vtkSetClampMacro(HD95Limit, double, 0.0, 10.0);
  vtkGetMacro(HD95Limit, double);
  ///@}
  ///@{
  /** Largest change of the bounding box on any axis, as a fraction (default 0.1). */
  vtkSetClampMacro(BoxTolerance, double, 0.0, 10.0);
  vtkGetMacro(BoxTolerance, double);
  ///@}
  ///@{
  /** Largest depth below the floor, as a fraction of the height (default 0.01). */
  vtkSetClampMacro(FloorTolerance, double, 0.0, 10.0);
  vtkGetMacro(FloorTolerance, double);
  ///@}
  ///@{
  /** Largest overlap of touching parts, as a fraction of the smaller (default 0.01). */
  vtkSetClampMacro(InterferenceLimit, double, 0.0, 1.0);
  vtkGetMacro(InterferenceLimit, double);
  ///@}
  ///@{
  /** Compute the interference volumes (CGAL corefinement per touching pair; default on). */
  vtkSetMacro(Interference, bool);
  vtkGetMacro(Interference, bool);
  vtkBooleanMacro(Interference, bool);
  ///@}
  ///@{
  /** Surface samples on each model for hd95 (default 4000). */
  vtkSetClampMacro(Samples, int, 10, 10000000);
  vtkGetMacro(Samples, int);
  ///@}
  ///@{
  /** Millimetres per model unit for the stock check; 0 (default) detects it from the size. */
  vtkSetClampMacro(MillimetresPerUnit, double, 0.0, VTK_DOUBLE_MAX); // 0: detect from the size
  vtkGetMacro(MillimetresPerUnit, double);
  ///@}
  ///@{
  /** A stock table (the form of Data/stock.json); empty: the project's. */
  vtkSetStringMacro(StockFile);
  vtkGetStringMacro(StockFile);
  ///@}
  ///@{
  /** After an update: the figures and whether every check passed. */
  vtkGetMacro(HD95, double);
  vtkGetVector3Macro(BoxRatio, double);
  vtkGetMacro(FloorDepth, double);
  vtkGetMacro(FeetLift, double);
  vtkGetMacro(LiftedFeet, int);
  vtkGetMacro(FloatingParts, int);
  vtkGetMacro(MaxInterference, double);
  vtkGetMacro(CollidingPairs, int);
  vtkGetMacro(OpenParts, int);
  vtkGetMacro(OffStockParts, int);
  vtkGetMacro(Passed, bool);
  ///@}

protected:
  vtkMesh2FabDesignCheck();
  ~vtkMesh2FabDesignCheck() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double HD95Limit = 0.05;
  double BoxTolerance = 0.1;
  double FloorTolerance = 0.01;
  double InterferenceLimit = 0.005;
  bool Interference = true;
  int Samples = 4000;
  double MillimetresPerUnit = 0.0;
  char* StockFile = nullptr;

  double HD95 = 0.0;
  double BoxRatio[3] = { 1.0, 1.0, 1.0 };
  double FloorDepth = 0.0;
  double FeetLift = 0.0;
  int LiftedFeet = 0;
  int FloatingParts = 0;
  double MaxInterference = 0.0;
  int CollidingPairs = 0;
  int OpenParts = 0;
  int OffStockParts = 0;
  bool Passed = false;

private:
  vtkMesh2FabDesignCheck(const vtkMesh2FabDesignCheck&) = delete;
  void operator=(const vtkMesh2FabDesignCheck&) = delete;
};

#endif
