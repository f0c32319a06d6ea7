/**
 * @file tsRoSyPicture.h
 * @brief Scene pieces shared by the CLI's N-RoSy pictures (`rosy`,
 * `rosy-design`): flat-colored actors, singularity spheres, the oblique view.
 */
#ifndef tsRoSyPicture_h
#define tsRoSyPicture_h

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace tensorscope::cli
{

/// Adds @p poly to @p renderer in one color (no scalars) and line width.
vtkActor* AddFlatActor(vtkRenderer* renderer, vtkPolyData* poly, double r, double g, double b,
  double width);

/// Spheres of @p radius at the singularities (vtkNRoSySingularities output,
/// its "Sign" array): positive red, negative blue.
void AddSingularitySpheres(vtkRenderer* renderer, vtkPolyData* singularities, double radius);

/// The oblique view of the N-RoSy pictures onto the center of @p bounds.
void AimObliqueCamera(vtkRenderer* renderer, const double bounds[6]);

} // namespace tensorscope::cli

#endif
