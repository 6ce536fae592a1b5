/**
 * @file   vtkMesh2FabArrayNames.h
 * @brief  The names of every array Mesh2Fab reads or writes (DESIGN.md).
 *
 * A Mesh2Fab model travels the pipeline as one vtkPolyData of triangles:
 *
 * Cell data (one value per triangle)
 * - PartId (vtkIdType): the part the triangle belongs to, 0..N-1.
 * - Material (int): its part's material, for colouring (0 unknown, 1 wood, 2 metal).
 *
 * Field data, one tuple per part (N)
 * - PartName (string), PartMaterial (int), PartMaterialConfidence (double),
 * - PartOBBCenter (3), PartOBBAxes (9: axis 0, axis 1, axis 2, largest extent
 *   first), PartOBBExtent (3, full side lengths, descending),
 * - PartArea, PartAreaRatio (A_P / A_obb), PartThickness (voted d*),
 *   PartShapeClass (int: 0 linear, 1 curvilinear, 2 planar, 3 other),
 * - PartSourceModel, PartSourcePart (after reform: which database part),
 * - PartFormed (int, after joint forming: 0 unchanged, 1 refined or cut,
 *   2 added by forming: a dowel).
 *
 * Field data, one tuple per contact (E)
 * - ContactPair (2 ids), ContactPoint (3), ContactDistance, ContactAngle
 *   (degrees in [0, 90], NaN for N/A); after the angle stage
 *   ContactAngleFeasibility, ContactAngleBefore (NaN for a contact the stage
 *   made) and ContactIsNew (int); JointType (string), JointTenonPart,
 *   JointMortisePart (-1 where not a tenon joint), JointConfidence,
 *   JointAmbiguous.
 *
 * Field data, one tuple per contact the angle stage broke: BrokenContactPair
 * (2 ids), BrokenContactPoint (3), BrokenContactAngle (the angle it had).
 *
 * Field data, one tuple per repetition edge: RepetitionPair (2 ids).
 *
 * Model-level field data: ModelScale (OBB diagonal, section 4.1),
 * ModelCategory (string, where known), ModelUpAxis (3: the unit up direction,
 * where known; the angle stage writes the one it used).
 *
 * The graph output of a filter holds lines between part centres and contact
 * points with the per-contact arrays as cell data, plus GraphEdgeKind
 * (0 contact, 1 repetition, 2 contact broken by the angle stage).
 *
 * The marker output of joint forming holds polylines (weld seams, fastener
 * axes and rings) with cell data MarkerContact (vtkIdType: the contact) and
 * JointType (string).
 */
#ifndef vtkMesh2FabArrayNames_h
#define vtkMesh2FabArrayNames_h

namespace mesh2fab
{
namespace arrays
{
// Cell data.
constexpr const char* PartId = "PartId";
constexpr const char* Material = "Material";
// Per part.
constexpr const char* PartName = "PartName";
constexpr const char* PartMaterial = "PartMaterial";
constexpr const char* PartMaterialConfidence = "PartMaterialConfidence";
constexpr const char* PartOBBCenter = "PartOBBCenter";
constexpr const char* PartOBBAxes = "PartOBBAxes";
constexpr const char* PartOBBExtent = "PartOBBExtent";
constexpr const char* PartArea = "PartArea";
constexpr const char* PartAreaRatio = "PartAreaRatio";
constexpr const char* PartThickness = "PartThickness";
constexpr const char* PartShapeClass = "PartShapeClass";
constexpr const char* PartSourceModel = "PartSourceModel";
constexpr const char* PartSourcePart = "PartSourcePart";
constexpr const char* PartFormed = "PartFormed";
constexpr const char* MarkerContact = "MarkerContact";
// Per contact.
constexpr const char* ContactPair = "ContactPair";
constexpr const char* ContactPoint = "ContactPoint";
constexpr const char* ContactDistance = "ContactDistance";
constexpr const char* ContactAngle = "ContactAngle";
constexpr const char* ContactAngleFeasibility = "ContactAngleFeasibility";
constexpr const char* ContactAngleBefore = "ContactAngleBefore";
constexpr const char* ContactIsNew = "ContactIsNew";
constexpr const char* JointType = "JointType";
constexpr const char* JointTenonPart = "JointTenonPart";
constexpr const char* JointMortisePart = "JointMortisePart";
constexpr const char* JointConfidence = "JointConfidence";
constexpr const char* JointAmbiguous = "JointAmbiguous";
// Filled by joint forming, per contact: how the joint was made ("cut",
// "marked", "fitted", "rests", "not formed", "none") and a note (the reason where it
// was not formed, the part trimmed to butt).
constexpr const char* JointStatus = "JointStatus";
constexpr const char* JointNote = "JointNote";
// Per contact broken by the angle stage.
constexpr const char* BrokenContactPair = "BrokenContactPair";
constexpr const char* BrokenContactPoint = "BrokenContactPoint";
constexpr const char* BrokenContactAngle = "BrokenContactAngle";
// Per repetition edge.
constexpr const char* RepetitionPair = "RepetitionPair";
// Per model.
constexpr const char* ModelScale = "ModelScale";
constexpr const char* ModelCategory = "ModelCategory";
constexpr const char* ModelUpAxis = "ModelUpAxis";
// Design check (vtkMesh2FabDesignCheck): per model.
constexpr const char* DesignHD95 = "DesignHD95";
constexpr const char* DesignBoxRatio = "DesignBoxRatio";
constexpr const char* DesignFloorDepth = "DesignFloorDepth";
constexpr const char* DesignFeetLift = "DesignFeetLift";
constexpr const char* DesignLiftedFeet = "DesignLiftedFeet";
constexpr const char* DesignFloatingParts = "DesignFloatingParts";
constexpr const char* DesignInputFloatingParts = "DesignInputFloatingParts";
constexpr const char* DesignMaxInterference = "DesignMaxInterference";
constexpr const char* DesignCollidingPairs = "DesignCollidingPairs";
constexpr const char* DesignOpenParts = "DesignOpenParts";
constexpr const char* DesignOffStockParts = "DesignOffStockParts";
constexpr const char* DesignChecks = "DesignChecks";       // names of the checks
constexpr const char* DesignCheckPassed = "DesignCheckPassed"; // 1/0 per check
constexpr const char* DesignPassed = "DesignPassed";
constexpr const char* DesignMillimetresPerUnit = "DesignMillimetresPerUnit";
// Design check: per part and per contact.
constexpr const char* PartSectionMm = "PartSectionMm";
constexpr const char* PartStockForm = "PartStockForm";
constexpr const char* PartClosed = "PartClosed";
constexpr const char* PartFloating = "PartFloating";
constexpr const char* ContactInterference = "ContactInterference";
// Graph output.
constexpr const char* GraphEdgeKind = "GraphEdgeKind";
} // namespace arrays
} // namespace mesh2fab

#endif
