/**
 * @class   vtkMesh2FabJointInference
 * @brief   stage 5 of Mesh2Fab: a joint type for every contact, learnt from the database
 *
 * Section 4.5 of the paper, "Fabrication type inference": each contact is
 * compared with every tagged joint of the database by the materials, boxes and
 * barycentre distance of its two parts and the angles between their principal
 * directions, and (beyond the paper, where a part is wooden) whether the
 * contact lies at each part's end or along it;
 * the k nearest tagged joints vote its type. A joint whose
 * runner-up type comes close is marked ambiguous (the paper's dashed joints).
 * For mortise and tenon and dovetail joints, the tenon is the part whose end
 * meets the other.
 *
 * Input 0: an analysed model with materials (after reform, or material
 * suggestion). Input 1 (optional): a database; the default database when not
 * connected. Output 0: the model with JointType, JointConfidence,
 * JointAmbiguous, JointTenonPart and JointMortisePart per contact. Output 1:
 * the graphs, colourable by joint type.
 */
#ifndef vtkMesh2FabJointInference_h
#define vtkMesh2FabJointInference_h

#include "mesh2fabFiltersModule.h" // For export macro
#include "vtkMesh2FabDatabaseStage.h"

class MESH2FABFILTERS_EXPORT vtkMesh2FabJointInference : public vtkMesh2FabDatabaseStage
{
public:
  static vtkMesh2FabJointInference* New();
  vtkTypeMacro(vtkMesh2FabJointInference, vtkMesh2FabDatabaseStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** k of the k-nearest-neighbour vote (default 5). */
  vtkSetClampMacro(Neighbours, int, 1, 1000);
  vtkGetMacro(Neighbours, int);
  ///@}
  ///@{
  /** Share of the winner's vote from which the runner-up makes a joint ambiguous (default 0.6). */
  vtkSetClampMacro(AmbiguityRatio, double, 0.0, 1.0);
  vtkGetMacro(AmbiguityRatio, double);
  ///@}
  ///@{
  /** sigma_b of rho_obb (default 0.1). */
  vtkSetClampMacro(SigmaObb, double, 1e-6, 10.0);
  vtkGetMacro(SigmaObb, double);
  ///@}
  ///@{
  /** sigma_pr of rho_pr on barycentre distances (default 0.2). */
  vtkSetClampMacro(SigmaDistance, double, 1e-6, 10.0);
  vtkGetMacro(SigmaDistance, double);
  ///@}
  ///@{
  /** sigma_oa of rho_oa on the 9 axis angles, degrees (default 360). */
  vtkSetClampMacro(SigmaAxisAngles, double, 1e-3, 10000.0);
  vtkGetMacro(SigmaAxisAngles, double);
  ///@}
  ///@{
  /**
   * Beyond the paper: sigma_e of the factor that compares whether the contact
   * lies at each of its parts' ends or along them (a butt, a lap, or ends
   * meeting), for contacts with a wooden part (default 0.3). 0 leaves it out:
   * the paper's potential.
   */
  vtkSetClampMacro(SigmaEndness, double, 0.0, 10.0);
  vtkGetMacro(SigmaEndness, double);
  ///@}

protected:
  vtkMesh2FabJointInference();
  ~vtkMesh2FabJointInference() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Neighbours = 5;
  double AmbiguityRatio = 0.6;
  double SigmaObb = 0.1;
  double SigmaDistance = 0.2;
  double SigmaAxisAngles = 360.0;
  double SigmaEndness = 0.3;

private:
  vtkMesh2FabJointInference(const vtkMesh2FabJointInference&) = delete;
  void operator=(const vtkMesh2FabJointInference&) = delete;
};

#endif
