/**
 * @file tsPicture.h
 * @brief The CLI's picture: a slice through the data colored by tensor mode.
 */
#ifndef tsPicture_h
#define tsPicture_h

#include <array>
#include <string>

class vtkDataObject;

namespace tensorscope::cli
{

struct PictureOptions
{
  std::string FileName;      ///< PNG to write
  std::string Title;         ///< text at the top
  std::array<int, 2> Size = { { 1024, 768 } };
  char SliceNormal = 'y';    ///< axis normal to the slice through the centre
};

/**
 * Renders offscreen: the slice through the centre of @p data normal to
 * SliceNormal, colored by its point array "Mode" (red planar, gray neutral,
 * green linear; thesis 6.4.1), with the data's outline, a color legend and the
 * title, and writes the PNG. Returns an empty string or the reason it failed.
 */
std::string RenderModeSlice(vtkDataObject* data, const PictureOptions& options);

} // namespace tensorscope::cli

#endif
