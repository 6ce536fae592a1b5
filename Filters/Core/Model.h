// The core model of Mesh2Fab: a multi-part furniture model as plain data.
//
// This is what travels between the algorithms of Filters/Core. It holds no
// VTK type; Filters/vtkMesh2FabModel converts it to and from the vtkPolyData
// that travels the VTK pipeline (array names in vtkMesh2FabArrayNames.h).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace mesh2fab
{

// Fabrication material of a part (DESIGN.md: 0 unknown, 1 wood, 2 metal).
enum class Material : int
{
  Unknown = 0,
  Wood = 1,
  Metal = 2,
};

// Shape class of a part (section 4.2, "Contact angle similarity").
enum class ShapeClass : int
{
  Linear = 0,      // elongated box-like part: its direction is the OBB's longest axis
  Curvilinear = 1, // thin bent part (tube, rod, arc): direction taken locally
  Planar = 2,      // board or panel: contact angles with it are N/A
  Other = 3,       // blocky or unclassified: contact angles with it are N/A
};

// Returns "unknown", "wood" or "metal".
const char* materialName(Material material);
// Parses "wood", "metal" or "unknown" (case-insensitive); returns false otherwise.
bool parseMaterial(const std::string& text, Material& material);
// Returns "linear", "curvilinear", "planar" or "other".
const char* shapeClassName(ShapeClass shapeClass);

// Oriented bounding box. Axes are unit, right-handed, ordered by extent.
struct OrientedBox
{
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); // column k is axis k
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();   // full side lengths, descending

  // Surface area of the box (A_obb of section 4.2).
  double area() const
  {
    return 2.0 * (extent[0] * extent[1] + extent[1] * extent[2] + extent[0] * extent[2]);
  }
  double volume() const { return extent[0] * extent[1] * extent[2]; }
  double diagonal() const { return extent.norm(); }
};

// One part: a triangle mesh and what the analysis knows of it.
struct Part
{
  std::string name;
  Eigen::MatrixX3d vertices; // #V by 3, model units
  Eigen::MatrixX3i faces;    // #F by 3, indices into vertices

  Material material = Material::Unknown;
  double materialConfidence = 0.0;

  // Filled by part analysis (section 4.1).
  OrientedBox box;
  double area = 0.0;      // A_P
  double areaRatio = 0.0; // A_P / A_obb
  double thickness = 0.0; // voted d*, model units; 0 when no ray hit the part
  ShapeClass shapeClass = ShapeClass::Other;

  // Filled by reform: which database model and part replaced this part (-1: none).
  int sourceModel = -1;
  int sourcePart = -1;
};

constexpr double notApplicable = std::numeric_limits<double>::quiet_NaN();

// One edge of the contact graph G_c.
struct Contact
{
  std::array<int, 2> parts{ { -1, -1 } };
  Eigen::Vector3d point = Eigen::Vector3d::Zero(); // c_ij
  double distance = 0.0;                           // minimum distance found
  double angle = notApplicable;                    // degrees in [0, 90], NaN for N/A
  std::string jointType;                           // tag, where known
  // Filled by joint inference (section 4.5).
  int tenonPart = -1;   // the part whose end enters the other, -1 where not a tenon joint
  int mortisePart = -1; // the part that receives it
  double jointConfidence = notApplicable; // share of the winning type among the neighbours
  bool jointAmbiguous = false;            // the second type came close (the paper's dashed joints)
  // Filled by angle optimization (section 4.4).
  double angleBefore = notApplicable; // angle of this pair before the stage, NaN for a new contact
  double feasibility = notApplicable; // of the angle after, from the material's histogram
  bool isNew = false;                 // the stage made this contact
};

// A multi-part model with its contact and repetition graphs.
struct Model
{
  std::vector<Part> parts;
  std::vector<Contact> contacts;
  std::vector<std::array<int, 2>> repetitions; // edges of G_r
  double scale = 0.0;                          // ModelScale: OBB diagonal of the whole model
  std::string category;                        // ModelCategory, where known
  bool analysed = false;                       // part analysis has filled the fields above
  bool jointsInferred = false; // joint inference has filled the contacts' joint fields
  // Angle optimization has filled the contacts' angleBefore, feasibility and
  // isNew, and brokenContacts lists the contacts it broke (as they were).
  bool anglesOptimized = false;
  std::vector<Contact> brokenContacts;
  // Unit up direction where the model says (ModelUpAxis), zero where unknown.
  Eigen::Vector3d up = Eigen::Vector3d::Zero();

  int numberOfParts() const { return static_cast<int>(parts.size()); }
  std::size_t numberOfTriangles() const;
};

// `v` written with `digits` decimals (as "%.*f"), for messages.
std::string decimals(double v, int digits);

} // namespace mesh2fab
