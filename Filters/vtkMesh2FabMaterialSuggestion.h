/**
 * @class   vtkMesh2FabMaterialSuggestion
 * @brief   stage 2 of Mesh2Fab: a material for every part, learnt from a tagged database
 *
 * Appendix A of the paper: each part gets wood or metal by loopy belief
 * propagation over its shape similarity to every database part of each
 * material (equ:mat_part), the similarity of each contacting pair to the
 * database's contacts by shape, barycentre distance and contact angle
 * (equ:mat_contact, weight Alpha), and a term that gives congruent parts one
 * material (equ:mat_congruent, weight Beta).
 *
 * Input 0: an analysed model (vtkMesh2FabPartAnalysis). Input 1 (optional):
 * a database (vtkMesh2FabDatabaseReader); the default database when it is
 * not connected. Output 0: the model with PartMaterial,
 * PartMaterialConfidence (the normalised belief) and the per-triangle
 * Material array. Output 1: the contact and repetition graphs.
 *
 * Parts listed in FixedMaterials ("seat=wood,leg_0=metal", names or part
 * ids), and, with UseInputMaterials, parts whose input PartMaterial is known,
 * keep their material and act as evidence.
 */
#ifndef vtkMesh2FabMaterialSuggestion_h
#define vtkMesh2FabMaterialSuggestion_h

#include "mesh2fabFiltersModule.h" // For export macro
#include "vtkMesh2FabDatabaseStage.h"

class MESH2FABFILTERS_EXPORT vtkMesh2FabMaterialSuggestion : public vtkMesh2FabDatabaseStage
{
public:
  static vtkMesh2FabMaterialSuggestion* New();
  vtkTypeMacro(vtkMesh2FabMaterialSuggestion, vtkMesh2FabDatabaseStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Weight alpha of the contact term (default 0.1, as the paper). */
  vtkSetClampMacro(Alpha, double, 0.0, 100.0);
  vtkGetMacro(Alpha, double);
  ///@}
  ///@{
  /** Weight beta of the repetition term (default 20). */
  vtkSetClampMacro(Beta, double, 0.0, 1000.0);
  vtkGetMacro(Beta, double);
  ///@}
  ///@{
  /** sigma_b of rho_obb on scale-free OBB sides (default 0.1). */
  vtkSetClampMacro(SigmaObb, double, 1e-6, 10.0);
  vtkGetMacro(SigmaObb, double);
  ///@}
  ///@{
  /** sigma_r of rho_area on area ratios (default 0.1). */
  vtkSetClampMacro(SigmaAreaRatio, double, 1e-6, 10.0);
  vtkGetMacro(SigmaAreaRatio, double);
  ///@}
  ///@{
  /** sigma_t of rho_thick on scale-free thickness (default 0.02). */
  vtkSetClampMacro(SigmaThickness, double, 1e-6, 10.0);
  vtkGetMacro(SigmaThickness, double);
  ///@}
  ///@{
  /** sigma_pr of rho_pr on scale-free barycentre distances (default 0.2). */
  vtkSetClampMacro(SigmaDistance, double, 1e-6, 10.0);
  vtkGetMacro(SigmaDistance, double);
  ///@}
  ///@{
  /** sigma_ca of rho_ca on contact angles, degrees (default 10). */
  vtkSetClampMacro(SigmaAngle, double, 1e-3, 180.0);
  vtkGetMacro(SigmaAngle, double);
  ///@}
  ///@{
  /** Use the pairwise contact term (default on); off leaves the unary term alone. */
  vtkSetMacro(UseContactTerm, bool);
  vtkGetMacro(UseContactTerm, bool);
  vtkBooleanMacro(UseContactTerm, bool);
  ///@}
  ///@{
  /** Use the contact-angle factor rho_ca inside the contact term (default on). */
  vtkSetMacro(UseAngleTerm, bool);
  vtkGetMacro(UseAngleTerm, bool);
  vtkBooleanMacro(UseAngleTerm, bool);
  ///@}
  ///@{
  /** Parts whose material is fixed: "name=wood,3=metal" (names or part ids). */
  vtkSetStringMacro(FixedMaterials);
  vtkGetStringMacro(FixedMaterials);
  ///@}
  ///@{
  /** Keep the input's known PartMaterial values as evidence (default off). */
  vtkSetMacro(UseInputMaterials, bool);
  vtkGetMacro(UseInputMaterials, bool);
  vtkBooleanMacro(UseInputMaterials, bool);
  ///@}
  ///@{
  /** Iterations of belief propagation at most (default 200). */
  vtkSetClampMacro(MaxIterations, int, 1, 100000);
  vtkGetMacro(MaxIterations, int);
  ///@}
  ///@{
  /** Message damping in [0, 0.95] (default 0.5). */
  vtkSetClampMacro(Damping, double, 0.0, 0.95);
  vtkGetMacro(Damping, double);
  ///@}
  ///@{
  /** Max-product instead of sum-product (default off). */
  vtkSetMacro(MaxProduct, bool);
  vtkGetMacro(MaxProduct, bool);
  vtkBooleanMacro(MaxProduct, bool);
  ///@}
  ///@{
  /** Folder of the training cache; empty for the default (~/.cache/mesh2fab). */
  vtkSetStringMacro(CacheDirectory);
  vtkGetStringMacro(CacheDirectory);
  ///@}

protected:
  vtkMesh2FabMaterialSuggestion();
  ~vtkMesh2FabMaterialSuggestion() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Alpha = 0.1;
  double Beta = 20.0;
  double SigmaObb = 0.1;
  double SigmaAreaRatio = 0.1;
  double SigmaThickness = 0.02;
  double SigmaDistance = 0.2;
  double SigmaAngle = 10.0;
  bool UseContactTerm = true;
  bool UseAngleTerm = true;
  char* FixedMaterials = nullptr;
  bool UseInputMaterials = false;
  int MaxIterations = 200;
  double Damping = 0.5;
  bool MaxProduct = false;

private:
  vtkMesh2FabMaterialSuggestion(const vtkMesh2FabMaterialSuggestion&) = delete;
  void operator=(const vtkMesh2FabMaterialSuggestion&) = delete;
};

#endif
