// The similarity metrics of section 4.2 ("Evaluating Similarity") and of the
// joint potential of section 4.5. Every length is scale-free: divided by the
// model's ModelScale before it is compared.
#pragma once

#include "Model.h"

#include <Eigen/Core>

namespace mesh2fab
{

struct SimilarityOptions
{
  double sigmaObb = 0.1;          // sigma_b of rho_obb
  double sigmaAreaRatio = 0.1;    // sigma_r of rho_area
  double sigmaThickness = 0.02;   // sigma_t of rho_thick
  double sigmaDistance = 0.2;     // sigma_pr of rho_pr
  double sigmaAngle = 10.0;       // sigma_ca of rho_ca, degrees
  double sigmaAxisAngles = 360.0; // sigma_oa of rho_oa, degrees
};

// The scale-free shape features of one part (section 5, "Performance": the
// 5-D feature of OBB dimensions, area ratio and thickness).
struct PartFeatures
{
  Eigen::Vector3d extent = Eigen::Vector3d::Zero(); // sorted OBB sides / ModelScale
  double areaRatio = 0.0;
  double thickness = 0.0; // d* / ModelScale
  Eigen::Matrix<double, 5, 1> vector() const
  {
    Eigen::Matrix<double, 5, 1> v;
    v << extent, areaRatio, thickness;
    return v;
  }
};

// Features of an analysed part of a model whose ModelScale is `scale`.
PartFeatures partFeatures(const Part& part, double scale);

// The exponent of a Gaussian term: -(difference / sigma)^2, the log of
// exp(-difference^2 / sigma^2). Suggestion, reform and joint inference sum
// these in the log domain; the rho_* below are their exponentials.
inline double logGaussian(double difference, double sigma)
{
  return -(difference * difference) / (sigma * sigma);
}
// log rho_obb, log rho_area, log rho_thick, and log rho_shp, their sum.
double logRhoObb(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options);
double logRhoArea(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options);
double logRhoThickness(
  const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options);
double logRhoShape(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options);

// rho_obb = exp(-|b_i - b_j|_1^2 / sigma_b^2) on the sorted extents.
double rhoObb(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options);
// rho_area = exp(-(r_i - r_j)^2 / sigma_r^2).
double rhoArea(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options);
// rho_thick = exp(-(t_i - t_j)^2 / sigma_t^2).
double rhoThickness(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options);
// rho_shp = rho_obb * rho_area * rho_thick (appendix A).
double rhoShape(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options);
// rho_pr = exp(-(d_ij - d_kl)^2 / sigma_pr^2) on barycentre distances.
double rhoDistance(double a, double b, const SimilarityOptions& options);
// rho_ca: 1 when both angles are N/A (NaN), 0 when one is, else exp(-(a - b)^2 / sigma_ca^2).
double rhoAngle(double a, double b, const SimilarityOptions& options);
// rho_oa on the 9-D vectors of angles between the principal directions of two OBBs.
double rhoAxisAngles(const Eigen::Matrix<double, 9, 1>& a,
  const Eigen::Matrix<double, 9, 1>& b,
  const SimilarityOptions& options);

// The 9-D vector a_ij of section 4.5: angles in degrees, in [0, 90], between
// axis k of box a and axis l of box b, row-major in (k, l).
Eigen::Matrix<double, 9, 1> axisAngles(const OrientedBox& a, const OrientedBox& b);

// Area-weighted centroid of a part's surface (its barycentre, section 4.2).
Eigen::Vector3d surfaceBarycenter(const Part& part);

} // namespace mesh2fab
