/**
 * @file tsNRoSyLICPicture.h
 * @brief Planar N-RoSy fields for LIC pictures: basis fields (eq. 3.14,
 * tsNRoSyBasisField.h) sampled on the pixel grid, their singularities from
 * the mesh core (tsNRoSySingularities.h on a triangulated square), the
 * design of a 4-RoSy with several singularities in the spirit of Fig. 4.1,
 * and an RGB picture of a LIC image with the singularities overlaid
 * (positive yellow, negative cyan, as in Fig. 4.1). VTK-free, header-only.
 *
 * Domain: the square [-1, 1]^2; pixel (i, j) of a size x size image lies at
 * (-1 + 2 i / (size - 1), -1 + 2 j / (size - 1)), row 0 at y = -1.
 */
#ifndef tsNRoSyLICPicture_h
#define tsNRoSyLICPicture_h

#include "tsNRoSyBasisField.h"
#include "tsNRoSyLIC.h"
#include "tsNRoSySingularities.h"
#include "tsProceduralMeshes.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tensorscope
{

/// A singularity in pixel coordinates.
struct PixelSingularity
{
  double X = 0.0, Y = 0.0;
  int IndexNumerator = 0; ///< index k / N
};

/// Design elements of a 4-RoSy with two +1/4 and two -1/4 singularities
/// and a regular background direction (cf. Fig. 4.1).
inline std::vector<RoSyDesignElement> Figure41Design()
{
  std::vector<RoSyDesignElement> e(5);
  e[0].Center = Eigen::Vector2d(-0.45, -0.40);
  e[0].Order = 1;
  e[0].Falloff = 2.0;
  e[1].Center = Eigen::Vector2d(0.50, 0.45);
  e[1].Order = 1;
  e[1].Falloff = 2.0;
  e[1].Phase = 0.3;
  e[2].Center = Eigen::Vector2d(0.45, -0.45);
  e[2].Order = -1;
  e[2].Falloff = 2.0;
  e[3].Center = Eigen::Vector2d(-0.40, 0.50);
  e[3].Order = -1;
  e[3].Falloff = 2.0;
  e[3].Phase = -0.2;
  e[4].Order = 0; // weak regular background
  e[4].Phase = 0.35;
  e[4].Strength = 0.15;
  return e;
}

/// The basis field sampled at the pixels of a size x size image of [-1, 1]^2.
inline RoSyImage SampleBasisField(const std::vector<RoSyDesignElement>& elements, int n, int size)
{
  RoSyImage f;
  f.Width = f.Height = size;
  f.N = n;
  f.W.resize(static_cast<size_t>(size) * size);
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const Eigen::Vector2d p(-1.0 + 2.0 * i / (size - 1), -1.0 + 2.0 * j / (size - 1));
      const std::complex<double> w = BasisFieldRepresentation(elements, n, p);
      f.W[static_cast<size_t>(j) * size + i] =
        std::complex<float>(static_cast<float>(w.real()), static_cast<float>(w.imag()));
    }
  }
  return f;
}

/// Singularities of the basis field (tsNRoSySingularities.h on a triangulated
/// square of @p cells x @p cells quads), in pixel coordinates of a size x
/// size image.
inline std::vector<PixelSingularity> BasisFieldSingularities(
  const std::vector<RoSyDesignElement>& elements, int n, int size, int cells = 64)
{
  TriangleMesh mesh = MakePlane(cells, 2.0);
  std::vector<PixelSingularity> out;
  if (!mesh.Build().empty())
  {
    return out;
  }
  RoSyConnection frames;
  frames.Build(mesh);
  RoSyField field;
  field.N = n;
  field.W.resize(mesh.Points.size());
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    // The representation in the global frame, turned into the vertex frame.
    const double frameAngle = std::atan2(frames.E1[v].y(), frames.E1[v].x());
    field.W[v] = BasisFieldRepresentation(elements, n, mesh.Points[v].head<2>()) * std::polar(1.0, -n * frameAngle);
  }
  for (const RoSySingularity& s : FindSingularities(mesh, frames, field))
  {
    PixelSingularity p;
    p.X = (s.Position.x() + 1.0) * 0.5 * (size - 1);
    p.Y = (s.Position.y() + 1.0) * 0.5 * (size - 1);
    p.IndexNumerator = s.IndexNumerator;
    out.push_back(p);
  }
  return out;
}

/// RGB bytes (row-major, row 0 first) of a LIC image in [0, 1] with discs
/// of radius @p radius at the singularities: yellow for positive indices,
/// cyan for negative ones, each with a dark rim.
inline std::vector<uint8_t> LICPicture(const std::vector<float>& lic, int width, int height,
  const std::vector<PixelSingularity>& singularities, double radius = 5.0)
{
  std::vector<uint8_t> rgb(3 * lic.size());
  for (size_t i = 0; i < lic.size(); ++i)
  {
    const float v = std::min(1.0f, std::max(0.0f, lic[i]));
    rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = static_cast<uint8_t>(std::lround(255.0f * v));
  }
  for (const PixelSingularity& s : singularities)
  {
    const std::array<uint8_t, 3> colour =
      s.IndexNumerator > 0 ? std::array<uint8_t, 3>{ { 255, 255, 0 } } : std::array<uint8_t, 3>{ { 0, 255, 255 } };
    const double outer = radius + 1.5;
    for (int y = std::max(0, static_cast<int>(s.Y - outer)); y <= std::min(height - 1, static_cast<int>(s.Y + outer) + 1);
         ++y)
    {
      for (int x = std::max(0, static_cast<int>(s.X - outer)); x <= std::min(width - 1, static_cast<int>(s.X + outer) + 1);
           ++x)
      {
        const double d = std::hypot(x - s.X, y - s.Y);
        if (d > outer)
        {
          continue;
        }
        uint8_t* p = &rgb[3 * (static_cast<size_t>(y) * width + x)];
        for (int c = 0; c < 3; ++c)
        {
          p[c] = d <= radius ? colour[c] : 0;
        }
      }
    }
  }
  return rgb;
}

} // namespace tensorscope

#endif
