// Small geometric helpers over triangle meshes (#V by 3 vertices, #F by 3 faces).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <vector>

namespace mesh2fab
{

// Axis-aligned box.
struct AlignedBox
{
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Eigen::Vector3d& p)
  {
    this->min = this->min.cwiseMin(p);
    this->max = this->max.cwiseMax(p);
  }
  bool empty() const { return (this->max.array() < this->min.array()).any(); }
  // The box grown by margin on every side.
  AlignedBox inflated(double margin) const
  {
    AlignedBox b = *this;
    b.min.array() -= margin;
    b.max.array() += margin;
    return b;
  }
  bool contains(const Eigen::Vector3d& p) const
  {
    return (p.array() >= this->min.array()).all() && (p.array() <= this->max.array()).all();
  }
  bool intersects(const AlignedBox& o) const
  {
    return (this->min.array() <= o.max.array()).all() && (o.min.array() <= this->max.array()).all();
  }
  AlignedBox intersection(const AlignedBox& o) const
  {
    AlignedBox b;
    b.min = this->min.cwiseMax(o.min);
    b.max = this->max.cwiseMin(o.max);
    return b;
  }
};

// Bounding box of all vertices.
AlignedBox boundingBox(const Eigen::MatrixX3d& vertices);
// The pairs {i, j}, i < j, of boxes that meet once each is grown by
// `margin`/2 on every side (boxes[i].inflated(margin) meets boxes[j]), sorted.
// A sweep along the boxes' widest axis: near-linear in the number of boxes
// when few meet, not all pairs.
std::vector<std::array<int, 2>> meetingBoxPairs(const std::vector<AlignedBox>& boxes, double margin = 0.0);

// Bounding box of one triangle.
AlignedBox triangleBox(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, int face);

// Area of triangle `face`.
double triangleArea(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, int face);
// Total surface area.
double surfaceArea(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces);
// Unit normal of triangle `face` (by its vertex order); zero for a degenerate triangle.
Eigen::Vector3d triangleNormal(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  int face);

// Splits every triangle whose longest edge is longer than `maxEdge` at that
// edge's midpoint, and again, until none is (triangles that share an edge
// share its midpoint where both split it; elsewhere the result has
// T-junctions). The shape does not change. When the result would have more
// than `maxFaces` triangles the mesh is left as it was and false returned.
// `parent`, when given, receives the original face of every resulting one.
bool bisectLongTriangles(Eigen::MatrixX3d& vertices,
  Eigen::MatrixX3i& faces,
  double maxEdge,
  Eigen::Index maxFaces,
  std::vector<int>* parent = nullptr);

// A point on a surface, with the triangle it lies on.
struct SurfaceSample
{
  Eigen::Vector3d position;
  int face;
};

// Draws `count` points uniformly by area over the triangles listed in `faceSubset`
// (all triangles when empty), handing each to `visit` as it is drawn (no
// list is kept), until `visit` returns false. Deterministic for a given
// generator state: the points of sampleSurface, in its order, so that the
// samples visited before a stop are the first of the whole draw.
void visitSurfaceSamples(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  std::size_t count,
  std::mt19937_64& generator,
  const std::function<bool(const SurfaceSample&)>& visit,
  const std::vector<int>& faceSubset = {});

// Draws `count` points uniformly by area over the triangles listed in `faceSubset`
// (all triangles when empty). Deterministic for a given generator state.
std::vector<SurfaceSample> sampleSurface(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  std::size_t count,
  std::mt19937_64& generator,
  const std::vector<int>& faceSubset = {});

// Draws points at about one per spacing^2 of area over the triangles in `faceSubset`,
// at most maxCount of them (the density is lowered to respect it).
std::vector<SurfaceSample> sampleSurfaceBySpacing(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  double spacing,
  std::size_t maxCount,
  std::mt19937_64& generator,
  const std::vector<int>& faceSubset = {});

// The faces without duplicates: a triangle whose three vertex positions (in any
// order or orientation) repeat an earlier one's is dropped, as are degenerate
// triangles (a repeated vertex index, or no area: collapsed onto a line or a
// point). Real meshes often hold both sides of a surface as twin triangles,
// which would double the area, and collapsed triangles far from the surface,
// which would stretch its box.
Eigen::MatrixX3i uniqueFaces(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces);

// The vertices that some face refers to, in their order (a part's mesh may
// carry the whole model's points).
Eigen::MatrixX3d referencedVertices(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces);

// The faces without stray pieces: connected pieces (vertices welded by
// position) that hold less than 1% of the surface's area and lie farther from
// the rest than a tenth of the rest's box diagonal (a few triangles of a
// neighbouring part exported with this one). The faces as given when there
// is no such piece, or no piece of 1% or more.
Eigen::MatrixX3i withoutStrayPieces(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces);

// Dominant principal direction (unit) of a point set; zero when fewer than two points.
Eigen::Vector3d principalDirection(const std::vector<Eigen::Vector3d>& points);

// Angle in degrees between two lines (directions up to sign), in [0, 90].
double lineAngleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// Moves every vertex of a closed surface `offset` along the area-weighted
// normal of the faces around its position (outward for a positive offset,
// whichever way the faces turn): vertices at one position move together, so
// that seams stay closed. On a thin wall (a bent sheet) it thickens the wall
// by twice the offset.
void offsetSurface(Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, double offset);

// Nothing of a part below the floor (heights along the unit `up`): where the
// part runs up and down (its `axis` within 60 degrees of `up`), the points
// below the floor slide along the axis onto it (a raked leg's square foot
// cut level); else the whole part is lifted. Returns how far it reached below.
double levelOnFloor(Eigen::MatrixX3d& vertices, const Eigen::Vector3d& axis, const Eigen::Vector3d& up,
  double floorHeight);

// A part that runs up and down (its `axis` within 60 degrees of `up`) and
// whose lowest point is above the floor by at most `largestGap` is
// stretched down onto it, its top end staying where it is (a leg left short
// by reform is made to reach the floor again). Returns the gap closed (0:
// untouched: lying across, on the floor already, or too far above it).
double reachFloor(Eigen::MatrixX3d& vertices, const Eigen::Vector3d& axis, const Eigen::Vector3d& up,
  double floorHeight, double largestGap);

// A leg standing on the floor (its `axis` within 45 degrees of `up`, its
// lowest point within `touch` of `floorHeight`) on a square-cut end, as a
// straight replacement of a raked leg stands on one corner of it, is cut
// level with the floor, as a raked leg's foot is sawn: the points of its
// bottom end (those of the faces square to the axis in its lowest tenth,
// and every point as low along the axis) slide along the axis onto the
// floor, so that it stands on its whole end. Returns the longest slide (0:
// untouched).
double levelFoot(Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, const Eigen::Vector3d& axis,
  const Eigen::Vector3d& up, double floorHeight, double touch);

// A unit vector square to `axis` (any one: the tangent planes of contacts
// and of the floor need a basis, whose choice does not change an equally
// weighted least-squares answer).
Eigen::Vector3d anyNormal(const Eigen::Vector3d& axis);

// A part lying across the floor (its `axis` more than 60 degrees from
// `up`) whose ends stood on it in the `original` (the lowest point of each
// end's tenth of the length within `tolerance` of `floorHeight`) and now
// stand higher, by at most `largestGap`, is sheared down along `up`, each
// point by the two ends' heights interpolated along the axis, so that both
// ends stand again (a runner whose straight replacement tilts up at one
// end). An end that did not stand is not moved. Returns the larger of the
// two ends' drops (0: untouched).
double settleOnFloor(Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3d& original,
  const Eigen::Vector3d& axis,
  const Eigen::Vector3d& up,
  double floorHeight,
  double tolerance,
  double largestGap);

// Whether a surface is closed: every edge (vertices welded by position)
// bounds exactly two faces. False for no faces.
bool isClosedSurface(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces);

} // namespace mesh2fab
