/**
 * @class   vtkMesh2FabWorkshopPlan
 * @brief   what to buy and how to cut it, what a formed model weighs and
 *          costs, and whether it stands
 *
 * Input: a formed Mesh2Fab model (Mesh2Fab Joint Forming; any analysed model
 * with its parts' materials will do).
 *
 * Every part is given the stock a maker buys for it from a catalogue
 * (CatalogueFile, else the project's Data/workshop.json): boards the sheet
 * good of the nearest thickness, bars the smallest timber or steel section
 * that covers them, tubes the nearest tube; boards are packed on sheets with
 * saw-through (guillotine) cuts, the kerf, a trim on every edge and the grain
 * along the sheet, bars cut from stock lengths by an exact bin packing. A
 * part longer or wider than any stock is flagged with the joint that would
 * split it. Mass and cost come from the formed solids and the catalogue's
 * densities and prices; stability from the centre of mass and the support
 * polygon on the floor (see Filters/Core/Workshop.h).
 *
 * Output 0 (vtkPolyData): the cutting layout in millimetres, sheets and bars
 * as quads in the plane z = 0, the parts on them (colour by PartId).
 * Output 1 (vtkTable): what to buy, a row per stock item and size.
 * Output 2 (vtkTable): per part its stock, size, mass, cost, over-size flag
 * and its place in the cutting layout.
 * Output 3 (vtkTable): stability, a row for tilting and one per load case,
 * the centre of mass and support polygon in its field data.
 * Output 4 (vtkTable): the assembly order, a step per part: the part, the
 * way it moves into place, the instruction (see Filters/Core/Assembly.h);
 * where no order exists, the parts left and what holds them.
 * Output 5 (vtkPolyData): the exploded view, every part moved out along its
 * way into place (AssemblyStep per part in the field data).
 *
 * Over-size parts, load cases that tip the model and a model with no
 * assembly order are reported as warnings.
 */
#ifndef vtkMesh2FabWorkshopPlan_h
#define vtkMesh2FabWorkshopPlan_h

#include "mesh2fabFiltersModule.h" // For export macro

#include "vtkPolyDataAlgorithm.h"

class vtkTable;

class MESH2FABFILTERS_EXPORT vtkMesh2FabWorkshopPlan : public vtkPolyDataAlgorithm
{
public:
  static vtkMesh2FabWorkshopPlan* New();
  vtkTypeMacro(vtkMesh2FabWorkshopPlan, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** A catalogue of stock to buy (the form of Data/workshop.json); empty: the project's. */
  vtkSetStringMacro(CatalogueFile);
  vtkGetStringMacro(CatalogueFile);
  ///@}

  ///@{
  /** Millimetres per model unit; 0 (the default): the model's own (Design Check), else guessed from its size. */
  vtkSetClampMacro(MillimetresPerUnit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MillimetresPerUnit, double);
  ///@}

  ///@{
  /** A model that tips when tilted by less than this many degrees is unstable (default 10). */
  vtkSetClampMacro(MinimumTippingAngle, double, 0.0, 90.0);
  vtkGetMacro(MinimumTippingAngle, double);
  ///@}

  ///@{
  /** The sitter's weight on a seat's centre, N (default 1000). */
  vtkSetClampMacro(SitterForce, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SitterForce, double);
  ///@}

  ///@{
  /** The load on the edges and corners of a top, N (default 500). */
  vtkSetClampMacro(TopEdgeForce, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TopEdgeForce, double);
  ///@}

  /** The outputs by name. */
  vtkPolyData* GetCuttingLayout();
  vtkTable* GetPurchases();
  vtkTable* GetParts();
  vtkTable* GetStability();
  vtkTable* GetAssembly();
  vtkPolyData* GetExplodedView();

protected:
  vtkMesh2FabWorkshopPlan();
  ~vtkMesh2FabWorkshopPlan() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* CatalogueFile = nullptr;
  double MillimetresPerUnit = 0.0;
  double MinimumTippingAngle = 10.0;
  double SitterForce = 1000.0;
  double TopEdgeForce = 500.0;

private:
  vtkMesh2FabWorkshopPlan(const vtkMesh2FabWorkshopPlan&) = delete;
  void operator=(const vtkMesh2FabWorkshopPlan&) = delete;
};

#endif
