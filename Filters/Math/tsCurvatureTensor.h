/**
 * @file tsCurvatureTensor.h
 * @brief Discrete curvature tensor of a triangle mesh (Meyer, Desbrun,
 * Schroeder, Barr 2003, as thesis 3.4 uses), principal curvatures and
 * directions, the (rho, phi, theta) decomposition of eq. 3.17, the surface
 * classification of Fig. 3.9, and the principal-direction 2-RoSy and
 * 4-RoSy cross field (Hertzmann-Zorin). VTK-free C++17 on Eigen.
 *
 * Per vertex i (Meyer et al.):
 *  - mixed Voronoi area A_i (Voronoi for non-obtuse triangles, half/quarter
 *    of the area for obtuse ones);
 *  - mean curvature normal 2 H n = (1 / 2A) sum_j (cot a_ij + cot b_ij)(x_i - x_j);
 *    H is signed against the vertex normal (positive on a sphere with outward
 *    normals);
 *  - Gaussian curvature K = (2 pi - sum of angles) / A (boundary: pi - ...);
 *  - kappa1,2 = H +- sqrt(max(H^2 - K, 0)), kappa1 >= kappa2;
 *  - principal directions: the eigenvectors of the symmetric 2x2 tensor B
 *    fitted by weighted least squares to the normal curvatures of the edges,
 *    kappa_ij = 2 (x_i - x_j).n / |x_i - x_j|^2 ~ d_ij^T B d_ij, d_ij the unit
 *    projection of the edge onto the tangent plane (weights: the cotangent
 *    weights times |x_i - x_j|^2).
 * The tensor reported is T = kappa1 e1 e1^T + kappa2 e2 e2^T (3x3, tangent).
 *
 * Eq. 3.17: rho = sqrt(kappa1^2 + kappa2^2), phi = atan((kappa1 + kappa2) /
 * (kappa1 - kappa2)) in [-pi/2, pi/2], theta in [0, pi) the angle of the
 * maximum principal direction in the vertex frame (tsNRoSy.h). Fig. 3.9:
 * planar if rho < delta; elliptic if |phi| > 3pi/8; hyperbolic if
 * |phi| < pi/8; cylindrical otherwise.
 *
 * Smoothing (SmoothCurvature): the per-vertex tensors are noisy on coarse
 * meshes; they may be averaged over a few vertex rings before (rho, phi,
 * theta) are taken, the neighbours' tensors parallel-transported into the
 * vertex frame (the traceless part of eq. 3.17 is a 2-RoSy).
 */
#ifndef tsCurvatureTensor_h
#define tsCurvatureTensor_h

#include "tsNRoSy.h"
#include "tsTriangleMesh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace tensorscope
{

/// Classification of Fig. 3.9 (values stored in the VTK arrays).
enum class SurfaceClass : int
{
  Planar = 0,
  Elliptic = 1,
  Hyperbolic = 2,
  Cylindrical = 3
};

struct CurvatureAtVertex
{
  double Area = 0.0; ///< mixed Voronoi area
  double MeanCurvature = 0.0;
  double GaussCurvature = 0.0;
  double Kappa1 = 0.0, Kappa2 = 0.0; ///< kappa1 >= kappa2
  Eigen::Vector3d E1 = Eigen::Vector3d::UnitX(); ///< maximum principal direction
  Eigen::Vector3d E2 = Eigen::Vector3d::UnitY(); ///< minimum principal direction
  Eigen::Matrix3d Tensor = Eigen::Matrix3d::Zero();
  double Rho = 0.0, Phi = 0.0, Theta = 0.0; ///< eq. 3.17
  bool Boundary = false;
};

/// (rho, phi) of eq. 3.17 from kappa1 >= kappa2.
inline void CurvatureRhoPhi(double k1, double k2, double& rho, double& phi)
{
  rho = std::sqrt(k1 * k1 + k2 * k2);
  phi = rho > 0.0 ? std::atan2(k1 + k2, k1 - k2) : 0.0; // k1 - k2 >= 0: [-pi/2, pi/2]
}

/// Fig. 3.9 classification; @p planarThreshold is delta (units of 1/length).
inline SurfaceClass ClassifyCurvature(double rho, double phi, double planarThreshold)
{
  if (!(rho >= planarThreshold))
  {
    return SurfaceClass::Planar;
  }
  const double a = std::abs(phi);
  if (a > 3.0 * RoSyPi / 8.0)
  {
    return SurfaceClass::Elliptic;
  }
  if (a < RoSyPi / 8.0)
  {
    return SurfaceClass::Hyperbolic;
  }
  return SurfaceClass::Cylindrical;
}

/// Sets theta (wrapped to [0, pi)), the principal directions E1, E2, the
/// tensor T and (rho, phi) of eq. 3.17 of @p cv at vertex @p i from the
/// angle @p theta of the maximum direction in the vertex frame and cv's
/// kappa1 >= kappa2.
inline void SetPrincipalFrame(const RoSyConnection& frames, int i, double theta, CurvatureAtVertex& cv)
{
  if (theta < 0.0)
  {
    theta += RoSyPi;
  }
  if (theta >= RoSyPi)
  {
    theta -= RoSyPi;
  }
  cv.Theta = theta;
  cv.E1 = frames.FromFrame(i, Eigen::Vector2d(std::cos(theta), std::sin(theta)));
  cv.E2 = frames.Normal[i].cross(cv.E1);
  cv.Tensor = cv.Kappa1 * cv.E1 * cv.E1.transpose() + cv.Kappa2 * cv.E2 * cv.E2.transpose();
  CurvatureRhoPhi(cv.Kappa1, cv.Kappa2, cv.Rho, cv.Phi);
}

/// Curvature of every vertex (Meyer et al.); theta is measured in
/// @p frames' vertex frames.
inline std::vector<CurvatureAtVertex> ComputeCurvature(const TriangleMesh& mesh, const RoSyConnection& frames)
{
  const int np = mesh.NumberOfPoints();
  std::vector<CurvatureAtVertex> out(np);
  std::vector<Eigen::Vector3d> meanNormal(np, Eigen::Vector3d::Zero());
  std::vector<double> angleSum(np, 0.0);
  // Edge cotangent weights (sum over the two triangles of (cot a + cot b)/2).
  std::vector<double> cotWeight(mesh.NumberOfEdges(), 0.0);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const auto& c = mesh.Triangles[t];
    double angle[3], cot[3];
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d u = mesh.Points[c[(k + 1) % 3]] - mesh.Points[c[k]];
      const Eigen::Vector3d v = mesh.Points[c[(k + 2) % 3]] - mesh.Points[c[k]];
      angle[k] = std::atan2(u.cross(v).norm(), u.dot(v));
      cot[k] = u.dot(v) / u.cross(v).norm();
    }
    const double area = mesh.FaceAreas[t];
    const bool obtuse = angle[0] > 0.5 * RoSyPi || angle[1] > 0.5 * RoSyPi || angle[2] > 0.5 * RoSyPi;
    for (int k = 0; k < 3; ++k)
    {
      const int i = c[k];
      angleSum[i] += angle[k];
      if (!obtuse)
      {
        // Voronoi area: 1/8 sum |PR|^2 cot Q over the two edges at i.
        const double lij2 = (mesh.Points[c[(k + 1) % 3]] - mesh.Points[i]).squaredNorm();
        const double lik2 = (mesh.Points[c[(k + 2) % 3]] - mesh.Points[i]).squaredNorm();
        out[i].Area += 0.125 * (lij2 * cot[(k + 2) % 3] + lik2 * cot[(k + 1) % 3]);
      }
      else
      {
        out[i].Area += angle[k] > 0.5 * RoSyPi ? 0.5 * area : 0.25 * area;
      }
      // Edge k (c[k], c[k+1]) is opposite corner k+2.
      cotWeight[mesh.EdgeId[t][k]] += 0.5 * cot[(k + 2) % 3];
    }
  }
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int a = mesh.Edges[e][0], b = mesh.Edges[e][1];
    const Eigen::Vector3d d = mesh.Points[a] - mesh.Points[b];
    meanNormal[a] += cotWeight[e] * d;
    meanNormal[b] -= cotWeight[e] * d;
  }
  // Boundary vertices.
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int e = 0; e < 3; ++e)
    {
      if (mesh.Neighbour[t][e] < 0)
      {
        out[mesh.Triangles[t][e]].Boundary = true;
        out[mesh.Triangles[t][(e + 1) % 3]].Boundary = true;
      }
    }
  }
  // Least-squares fit of B per vertex: accumulate normal equations.
  std::vector<Eigen::Matrix3d> M(np, Eigen::Matrix3d::Zero());
  std::vector<Eigen::Vector3d> r(np, Eigen::Vector3d::Zero());
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    for (int s = 0; s < 2; ++s)
    {
      const int i = mesh.Edges[e][s], j = mesh.Edges[e][1 - s];
      const Eigen::Vector3d d = mesh.Points[j] - mesh.Points[i];
      const double len2 = d.squaredNorm();
      const Eigen::Vector2d p = frames.ToFrame(i, d);
      const double pl = p.norm();
      if (!(pl > 0.0))
      {
        continue;
      }
      const double kn = -2.0 * d.dot(frames.Normal[i]) / len2;
      const Eigen::Vector2d u = p / pl;
      const Eigen::Vector3d a(u.x() * u.x(), 2.0 * u.x() * u.y(), u.y() * u.y());
      const double w = std::max(cotWeight[e], 1e-3) * len2;
      M[i] += w * a * a.transpose();
      r[i] += w * kn * a;
    }
  }
  for (int i = 0; i < np; ++i)
  {
    CurvatureAtVertex& cv = out[i];
    if (!(cv.Area > 0.0))
    {
      continue;
    }
    const Eigen::Vector3d& n = frames.Normal[i];
    cv.MeanCurvature = 0.5 * meanNormal[i].dot(n) / cv.Area; // (1/A) sum w_ij (x_i - x_j) = 2 H n
    cv.GaussCurvature = ((cv.Boundary ? RoSyPi : RoSyTwoPi) - angleSum[i]) / cv.Area;
    const double disc = std::sqrt(std::max(cv.MeanCurvature * cv.MeanCurvature - cv.GaussCurvature, 0.0));
    cv.Kappa1 = cv.MeanCurvature + disc;
    cv.Kappa2 = cv.MeanCurvature - disc;
    // Directions from the fitted tensor.
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    Eigen::Matrix3d Mi = M[i] + 1e-12 * M[i].trace() * Eigen::Matrix3d::Identity();
    if (Mi.trace() > 0.0)
    {
      b = Mi.ldlt().solve(r[i]);
    }
    Eigen::Matrix2d B;
    B << b[0], b[1], b[1], b[2];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(B);
    const Eigen::Vector2d e1 = es.eigenvectors().col(1); // largest eigenvalue
    SetPrincipalFrame(frames, i, std::atan2(e1.y(), e1.x()), cv);
  }
  return out;
}

/// The traceless part of the shape operator at a vertex in its frame, as a
/// 2-RoSy (eq. 3.17: the tensor is its mean curvature (kappa1 + kappa2) / 2
/// plus this part, of modulus (kappa1 - kappa2) / 2 and angle 2 theta).
inline std::complex<double> TracelessCurvature(const CurvatureAtVertex& c)
{
  return std::polar(0.5 * (c.Kappa1 - c.Kappa2), 2.0 * c.Theta);
}

/// The curvature tensors of @p curv averaged over geodesic neighbourhoods
/// (as Hertzmann-Zorin, Alliez et al. and Cohen-Steiner-Morvan average the
/// tensor over a disk): each of @p iterations replaces the shape operator of
/// every vertex by the area-weighted (mixed Voronoi area) mean over the
/// vertex and its one-ring, the neighbours' tensors transported into the
/// vertex frame along the edge (tsNRoSy.h): the mean curvature as it is, the
/// traceless 2-RoSy (TracelessCurvature) turned by twice the edge angle.
/// kappa1,2 = H +- |D|, theta = arg(D) / 2, then the directions, the tensor
/// and (rho, phi) as ComputeCurvature sets them; K = kappa1 kappa2. Vertices
/// without area keep their values and add nothing.
inline std::vector<CurvatureAtVertex> SmoothCurvature(const TriangleMesh& mesh, const RoSyConnection& frames,
  const std::vector<CurvatureAtVertex>& curv, int iterations)
{
  std::vector<CurvatureAtVertex> out = curv;
  if (iterations <= 0)
  {
    return out;
  }
  const int np = mesh.NumberOfPoints();
  std::vector<double> h(np), hs(np), ws(np);
  std::vector<std::complex<double>> d(np), ds(np);
  for (int i = 0; i < np; ++i)
  {
    h[i] = 0.5 * (curv[i].Kappa1 + curv[i].Kappa2);
    d[i] = TracelessCurvature(curv[i]);
  }
  for (int it = 0; it < iterations; ++it)
  {
    for (int i = 0; i < np; ++i)
    {
      const double a = std::max(curv[i].Area, 0.0);
      ws[i] = a;
      hs[i] = a * h[i];
      ds[i] = a * d[i];
    }
    for (int e = 0; e < mesh.NumberOfEdges(); ++e)
    {
      // theta at a corresponds to theta + EdgeAngle at b: D turns by twice.
      const int a = mesh.Edges[e][0], b = mesh.Edges[e][1];
      const std::complex<double> turn = std::polar(1.0, 2.0 * frames.EdgeAngle[e]);
      const double wa = std::max(curv[a].Area, 0.0), wb = std::max(curv[b].Area, 0.0);
      ws[b] += wa;
      hs[b] += wa * h[a];
      ds[b] += wa * d[a] * turn;
      ws[a] += wb;
      hs[a] += wb * h[b];
      ds[a] += wb * d[b] * std::conj(turn);
    }
    for (int i = 0; i < np; ++i)
    {
      if (curv[i].Area > 0.0 && ws[i] > 0.0)
      {
        h[i] = hs[i] / ws[i];
        d[i] = ds[i] / ws[i];
      }
    }
  }
  for (int i = 0; i < np; ++i)
  {
    CurvatureAtVertex& cv = out[i];
    if (!(cv.Area > 0.0))
    {
      continue;
    }
    const double r = std::abs(d[i]);
    cv.MeanCurvature = h[i];
    cv.Kappa1 = h[i] + r;
    cv.Kappa2 = h[i] - r;
    cv.GaussCurvature = cv.Kappa1 * cv.Kappa2;
    SetPrincipalFrame(frames, i, r > 0.0 ? 0.5 * std::arg(d[i]) : cv.Theta, cv);
  }
  return out;
}

/// ComputeCurvature, then SmoothCurvature with @p tensorSmoothing
/// iterations (0: the per-vertex tensors of Meyer et al.).
inline std::vector<CurvatureAtVertex> ComputeCurvature(
  const TriangleMesh& mesh, const RoSyConnection& frames, int tensorSmoothing)
{
  return SmoothCurvature(mesh, frames, ComputeCurvature(mesh, frames), tensorSmoothing);
}

/// Representation vector of the principal-direction N-RoSy at a vertex:
/// the maximum direction theta as a member, N = 2 (line field) or 4 (cross
/// field: both principal directions), strength |kappa1 - kappa2| / 2 when
/// @p anisotropyStrength, else 1.
inline std::complex<double> PrincipalRepresentation(const CurvatureAtVertex& c, int n, bool anisotropyStrength)
{
  const double r = anisotropyStrength ? 0.5 * std::abs(c.Kappa1 - c.Kappa2) : 1.0;
  return std::polar(r, n * c.Theta);
}

} // namespace tensorscope

#endif
