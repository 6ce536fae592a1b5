/**
 * @class   vtkMesh2FabJointForming
 * @brief   Stage 6 of Mesh2Fab: part refinement, then the joints cut or marked
 *
 * Section 4.5 of "Mesh2Fab: Reforming Shapes for Material-specific
 * Fabrication". First, where the parts of a tenon joint cannot hold it (a
 * tenon thicker than its mortise part, a tenon that would come out of the far
 * side), the parts' OBB sides closest to the current ones that can (centres
 * fixed, walls of WallFraction of the mortise part's depth) are found by
 * quadratic programming (CGAL's exact solver) and the parts scaled to them
 * (RefineParts). Then every joint (JointType, from Mesh2Fab Joint Inference or
 * tagged) is formed by constructive solid geometry on the parts' closed
 * meshes (CGAL's corefinement): mortise and tenon (TenonThicknessFraction of
 * the tenon part's thickness by TenonWidthFraction of its width,
 * TenonDepthFraction of the mortise part's depth long), dovetails (through
 * tails at a corner, a sliding dovetail elsewhere), dowels (holes in both
 * parts; the dowels are added to the model as parts) and half laps; every cut
 * leaves the fit Clearance. Welds, bolts, screws and rivets are not cut but
 * marked: output 2 holds their seams and axes as polylines.
 *
 * Parts that are not closed solids are left as they are, with a warning naming
 * the part and the reason. The output is the model with the formed parts (the
 * analysis arrays describe the design as it was, but for refined parts and
 * added dowels), PartFormed marking the parts that changed (1) or were added
 * (2); output 1 is its graph; output 2 the markers.
 */
#ifndef vtkMesh2FabJointForming_h
#define vtkMesh2FabJointForming_h

#include "mesh2fabFiltersModule.h" // For export macro
#include <limits>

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
  vtkSetClampMacro(MillimetresPerUnit, double, std::numeric_limits<double>::min(), VTK_DOUBLE_MAX);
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
  /** Whether parts are refined (made able to hold their tenon joints) first (default on). */
  vtkSetMacro(RefineParts, bool);
  vtkGetMacro(RefineParts, bool);
  vtkBooleanMacro(RefineParts, bool);
  ///@}
  ///@{
  /** The wall beside and beyond a tenon, as a fraction of the mortise part's depth (0.1). */
  vtkSetClampMacro(WallFraction, double, 0.0, 0.49);
  vtkGetMacro(WallFraction, double);

  /**
   * Trim touching parts that enter each other before the joints, so that they
   * butt: the end part minus the face part, or the face part notched where the
   * end part passes through (default on).
   */
  vtkSetMacro(TrimOverlaps, bool);
  vtkGetMacro(TrimOverlaps, bool);
  vtkBooleanMacro(TrimOverlaps, bool);
  ///@}

  ///@{
  /**
   * After an update: joints cut or marked, joints left unformed (a part is not
   * a solid, or the geometry does not allow the joint), parts refined, and
   * parts added (dowels).
   */
  vtkGetMacro(FormedJoints, int);
  vtkGetMacro(SkippedJoints, int);
  vtkGetMacro(RefinedParts, int);
  vtkGetMacro(AddedParts, int);
  vtkGetMacro(TrimmedParts, int);
  vtkGetMacro(OverlappingPairs, int);
  vtkGetMacro(MovedParts, int);
  ///@}

  /**
   * After an update: the trims whose first cut was made ahead on a second
   * thread and used (the parts are the same either way).
   */
  vtkGetMacro(CutsAhead, int);

protected:
  vtkMesh2FabJointForming();
  ~vtkMesh2FabJointForming() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Clearance = 0.2;
  double MillimetresPerUnit = 1000.0;
  double TenonThicknessFraction = 1.0 / 3.0;
  double TenonWidthFraction = 2.0 / 3.0;
  double TenonDepthFraction = 2.0 / 3.0;
  bool RefineParts = true;
  double WallFraction = 0.1;
  int FormedJoints = 0;
  int SkippedJoints = 0;
  int RefinedParts = 0;
  int AddedParts = 0;
  bool TrimOverlaps = true;
  int TrimmedParts = 0;
  int OverlappingPairs = 0;
  int MovedParts = 0;
  int CutsAhead = 0;

private:
  vtkMesh2FabJointForming(const vtkMesh2FabJointForming&) = delete;
  void operator=(const vtkMesh2FabJointForming&) = delete;
};

#endif
