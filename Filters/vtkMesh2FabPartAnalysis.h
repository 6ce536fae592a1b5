/**
 * @class   vtkMesh2FabPartAnalysis
 * @brief   stage 1 of Mesh2Fab: part boxes, thickness, contact and repetition graphs
 *
 * Analyses each part of a Mesh2Fab model as section 4.1 of the paper
 * (Yang, Wang, Mitra, "Mesh2Fab") says: an oriented bounding box by PCA
 * refined by rotating calipers, the area ratio A_P / A_obb, the thickness d*
 * voted by rays from surface samples, and the shape class used for contact
 * angles (section 4.2). Over the model: ModelScale (the OBB diagonal), the
 * contact graph (parts closer than d_c, with contact points and contact
 * angles) and the repetition graph (congruent parts by OBB alignment and RMS
 * distance).
 *
 * Input: polygons with a PartId cell array (parts by face connectivity where
 * it is absent). Output port 0: the input, triangulated, with every array of
 * vtkMesh2FabArrayNames.h that this stage computes; the input's own arrays
 * are kept. Output port 1: the contact and repetition graphs as lines.
 *
 * Lengths given as fractions are fractions of ModelScale, so the analysis
 * does not depend on the model's units; results are in the model's units.
 *
 * @warning Parts that are open flat sheets get thickness 0, with a warning.
 * @sa vtkMesh2FabPartReader
 */
#ifndef vtkMesh2FabPartAnalysis_h
#define vtkMesh2FabPartAnalysis_h

#include "mesh2fabFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class MESH2FABFILTERS_EXPORT vtkMesh2FabPartAnalysis : public vtkPolyDataAlgorithm
{
public:
  static vtkMesh2FabPartAnalysis* New();
  vtkTypeMacro(vtkMesh2FabPartAnalysis, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Contact threshold d_c as a fraction of ModelScale (default 0.01). */
  vtkSetClampMacro(ContactDistance, double, 0.0, 1.0);
  vtkGetMacro(ContactDistance, double);
  ///@}

  ///@{
  /** Number of surface samples that vote for the thickness (default 1000, as the paper). */
  vtkSetClampMacro(ThicknessSamples, int, 1, 1000000);
  vtkGetMacro(ThicknessSamples, int);
  ///@}

  ///@{
  /** Width of a thickness vote bin as a fraction of ModelScale (default 0.001). */
  vtkSetClampMacro(ThicknessBinWidth, double, 1e-9, 1.0);
  vtkGetMacro(ThicknessBinWidth, double);
  ///@}

  ///@{
  /** RMS distance below which aligned parts are congruent, as a fraction of ModelScale (default
   * 0.005). */
  vtkSetClampMacro(RepetitionTolerance, double, 0.0, 1.0);
  vtkGetMacro(RepetitionTolerance, double);
  ///@}

  ///@{
  /** Whether mirror images (left and right arms) count as repetitions (default on). */
  vtkSetMacro(MirroredRepetitions, bool);
  vtkGetMacro(MirroredRepetitions, bool);
  vtkBooleanMacro(MirroredRepetitions, bool);
  ///@}

  ///@{
  /** Longest over middle OBB side from which a part is elongated (default 3). */
  vtkSetClampMacro(ElongationRatio, double, 1.0, 1000.0);
  vtkGetMacro(ElongationRatio, double);
  ///@}

  ///@{
  /** Radius of the neighbourhood whose samples give a curved part's direction at a contact, as a
   * fraction of ModelScale (default 0.05). */
  vtkSetClampMacro(AngleNeighborhood, double, 1e-6, 1.0);
  vtkGetMacro(AngleNeighborhood, double);
  ///@}

  ///@{
  /** Seed of the random surface sampling; the result is deterministic for a seed. */
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

protected:
  vtkMesh2FabPartAnalysis();
  ~vtkMesh2FabPartAnalysis() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double ContactDistance = 0.01;
  int ThicknessSamples = 1000;
  double ThicknessBinWidth = 0.001;
  double RepetitionTolerance = 0.005;
  bool MirroredRepetitions = true;
  double ElongationRatio = 3.0;
  double AngleNeighborhood = 0.05;
  int Seed = 20140101;

private:
  vtkMesh2FabPartAnalysis(const vtkMesh2FabPartAnalysis&) = delete;
  void operator=(const vtkMesh2FabPartAnalysis&) = delete;
};

#endif
