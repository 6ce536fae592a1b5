#include "Similarity.h"

#include "Geometry.h"

#include <Eigen/Geometry>

#include <cmath>

namespace mesh2fab
{

PartFeatures partFeatures(const Part& part, double scale)
{
  PartFeatures f;
  const double s = scale > 0.0 ? scale : 1.0;
  f.extent = part.box.extent / s;
  f.areaRatio = part.areaRatio;
  f.thickness = part.thickness / s;
  return f;
}

double logRhoObb(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options)
{
  return logGaussian((a.extent - b.extent).cwiseAbs().sum(), options.sigmaObb);
}

double logRhoArea(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options)
{
  return logGaussian(a.areaRatio - b.areaRatio, options.sigmaAreaRatio);
}

double logRhoThickness(
  const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options)
{
  return logGaussian(a.thickness - b.thickness, options.sigmaThickness);
}

double logRhoShape(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options)
{
  return logRhoObb(a, b, options) + logRhoArea(a, b, options) + logRhoThickness(a, b, options);
}

namespace
{
double gaussian(double difference, double sigma)
{
  return std::exp(logGaussian(difference, sigma));
}
} // namespace

double rhoObb(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options)
{
  return std::exp(logRhoObb(a, b, options));
}

double rhoArea(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options)
{
  return std::exp(logRhoArea(a, b, options));
}

double rhoThickness(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options)
{
  return std::exp(logRhoThickness(a, b, options));
}

double rhoShape(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& options)
{
  return rhoObb(a, b, options) * rhoArea(a, b, options) * rhoThickness(a, b, options);
}

double rhoDistance(double a, double b, const SimilarityOptions& options)
{
  return gaussian(a - b, options.sigmaDistance);
}

double rhoAngle(double a, double b, const SimilarityOptions& options)
{
  const bool naA = std::isnan(a);
  const bool naB = std::isnan(b);
  if (naA && naB)
  {
    return 1.0;
  }
  if (naA || naB)
  {
    return 0.0;
  }
  return gaussian(a - b, options.sigmaAngle);
}

double rhoAxisAngles(const Eigen::Matrix<double, 9, 1>& a,
  const Eigen::Matrix<double, 9, 1>& b,
  const SimilarityOptions& options)
{
  return std::exp(-(a - b).squaredNorm() / (options.sigmaAxisAngles * options.sigmaAxisAngles));
}

Eigen::Matrix<double, 9, 1> axisAngles(const OrientedBox& a, const OrientedBox& b)
{
  Eigen::Matrix<double, 9, 1> angles;
  for (int k = 0; k < 3; ++k)
  {
    for (int l = 0; l < 3; ++l)
    {
      const double value = lineAngleDegrees(a.axes.col(k), b.axes.col(l));
      angles[3 * k + l] = std::isnan(value) ? 90.0 : value;
    }
  }
  return angles;
}

Eigen::Vector3d surfaceBarycenter(const Part& part)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (int f = 0; f < static_cast<int>(part.faces.rows()); ++f)
  {
    const double a = triangleArea(part.vertices, part.faces, f);
    const Eigen::Vector3d c =
      (part.vertices.row(part.faces(f, 0)) + part.vertices.row(part.faces(f, 1)) +
        part.vertices.row(part.faces(f, 2)))
        .transpose() /
      3.0;
    sum += a * c;
    area += a;
  }
  if (area > 0.0)
  {
    return sum / area;
  }
  return part.vertices.rows() > 0 ? Eigen::Vector3d(part.vertices.colwise().mean().transpose())
                                  : Eigen::Vector3d::Zero();
}

} // namespace mesh2fab
