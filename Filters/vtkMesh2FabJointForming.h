/**
 * @class   vtkMesh2FabJointForming
 * @brief   Stage 6 of Mesh2Fab: tenons and mortises cut into the parts
 *
 * Section 4.5 of "Mesh2Fab: Reforming Shapes for Material-specific
 * Fabrication": for every mortise-and-tenon joint (JointType with
 * JointTenonPart and JointMortisePart, from Mesh2Fab Joint Inference or
 * tagged), the tenon is added to the tenon part and the mortise, grown by the
 * fit Clearance, cut out of the mortise part, by CGAL's corefinement on the
 * parts' closed meshes. The tenon stands on the tenon part's end face:
 * TenonThicknessFraction of its thickness by TenonWidthFraction of its width,
 * TenonDepthFraction of the mortise part's depth long.
 *
 * Parts that are not closed solids are left as they are, with a warning naming
 * the part and the reason; other joint types are not cut. The output is the
 * model with the formed parts (the analysis arrays describe the design as it
 * was), PartFormed marking the parts that changed; output 1 is its graph.
 */
#ifndef vtkMesh2FabJointForming_h
#define vtkMesh2FabJointForming_h

#include "mesh2fabFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class MESH2FABFILTERS_EXPORT vtkMesh2FabJointForming : public vtkPolyDataAlgorithm
{
public:
  static vtkMesh2FabJointForming* New();
  vtkTypeMacro(vtkMesh2FabJointForming, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Fit clearance between tenon and mortise, in millimetres (default 0.2). */
  vtkSetClampMacro(Clearance, double, 0.0, 100.0);
  vtkGetMacro(Clearance, double);
  ///@}
  ///@{
  /** Millimetres per model unit (default 1000: models in metres). */
  vtkSetClampMacro(MillimetresPerUnit, double, 1e-9, 1e9);
  vtkGetMacro(MillimetresPerUnit, double);
  ///@}
  ///@{
  /** The tenon's thickness, width and length as fractions (defaults 1/3, 2/3, 2/3). */
  vtkSetClampMacro(TenonThicknessFraction, double, 0.01, 1.0);
  vtkGetMacro(TenonThicknessFraction, double);
  vtkSetClampMacro(TenonWidthFraction, double, 0.01, 1.0);
  vtkGetMacro(TenonWidthFraction, double);
  vtkSetClampMacro(TenonDepthFraction, double, 0.01, 1.0);
  vtkGetMacro(TenonDepthFraction, double);
  ///@}

  ///@{
  /** After an update: joints cut, and joints left uncut because a part is not a solid. */
  vtkGetMacro(FormedJoints, int);
  vtkGetMacro(SkippedJoints, int);
  ///@}

protected:
  vtkMesh2FabJointForming();
  ~vtkMesh2FabJointForming() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Clearance = 0.2;
  double MillimetresPerUnit = 1000.0;
  double TenonThicknessFraction = 1.0 / 3.0;
  double TenonWidthFraction = 2.0 / 3.0;
  double TenonDepthFraction = 2.0 / 3.0;
  int FormedJoints = 0;
  int SkippedJoints = 0;

private:
  vtkMesh2FabJointForming(const vtkMesh2FabJointForming&) = delete;
  void operator=(const vtkMesh2FabJointForming&) = delete;
};

#endif
