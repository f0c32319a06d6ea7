/**
 * @class   vtkNRoSyMeshSource
 * @brief   procedural triangle meshes for N-RoSy fields (plane, disk, sphere, torus, genus 2, two cubes, Platonic solids)
 *
 * Closed or open, planar or curved test surfaces (thesis 3.2.1, Fig. 3.2,
 * 3.4): PLANE ([-1, 1]^2, Resolution quads a side), DISK (unit disk,
 * Resolution rings), SPHERE (icosphere subdivided Resolution times), TORUS
 * (radii 1 and 0.4, 4 Resolution x 2 Resolution), GENUS2 (rounded plate
 * with two holes), TWO_CUBES (two rounded cubes joined by a bar, Fig. 3.4),
 * and the Platonic solids TETRAHEDRON, CUBE, OCTAHEDRON, ICOSAHEDRON,
 * DODECAHEDRON (on the unit sphere, flat-subdivided Resolution times). For
 * the Platonic solids the output also holds the natural N-RoSy field
 * (point array "NaturalField", field data "RoSyOrder" = 2, 4, 3, 6, 10):
 * parallel in every face and continuous across edges, with one singularity
 * of index 1/N at every corner. Field data "EulerCharacteristic".
 */
#ifndef vtkNRoSyMeshSource_h
#define vtkNRoSyMeshSource_h

#include "TensorScopeFiltersNRoSyModule.h"
#include "vtkPolyDataAlgorithm.h"

class TENSORSCOPEFILTERSNROSY_EXPORT vtkNRoSyMeshSource : public vtkPolyDataAlgorithm
{
public:
  static vtkNRoSyMeshSource* New();
  vtkTypeMacro(vtkNRoSyMeshSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MeshTypes
  {
    PLANE = 0,
    DISK,
    SPHERE,
    TORUS,
    GENUS2,
    TWO_CUBES,
    TETRAHEDRON,
    CUBE,
    OCTAHEDRON,
    ICOSAHEDRON,
    DODECAHEDRON
  };

  ///@{
  /** Which mesh. Default SPHERE. */
  vtkSetClampMacro(MeshType, int, PLANE, DODECAHEDRON);
  vtkGetMacro(MeshType, int);
  ///@}

  ///@{
  /**
   * Resolution: grid size (PLANE, default use 16 when 0), rings (DISK),
   * subdivision levels (SPHERE, Platonic solids), quarter of the segments
   * around (TORUS), voxel-face splits (GENUS2, TWO_CUBES). Default 3.
   */
  vtkSetClampMacro(Resolution, int, 0, 64);
  vtkGetMacro(Resolution, int);
  ///@}

  /** Name of a mesh type ("sphere", ...), or null. */
  static const char* GetMeshTypeName(int type);
  /** Mesh type of a name, -1 if unknown. */
  static int GetMeshTypeFromName(const char* name);

protected:
  vtkNRoSyMeshSource();
  ~vtkNRoSyMeshSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int MeshType = SPHERE;
  int Resolution = 3;

private:
  vtkNRoSyMeshSource(const vtkNRoSyMeshSource&) = delete;
  void operator=(const vtkNRoSyMeshSource&) = delete;
};

#endif
