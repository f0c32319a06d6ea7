/**
 * @class   vtkNRoSySurfaceLICOverlays
 * @brief   the singularity and separatrix overlays of an N-RoSy LIC picture
 *          (thesis Fig. 4.1, 4.9): positive singularities yellow, negative
 *          cyan, separatrices red
 *
 * Runs vtkNRoSySingularities and vtkNRoSySeparatrices on the field drawn by
 * vtkNRoSySurfaceLICMapper (same input: triangles, a 3-component point array
 * of member vectors, Order or field data "RoSyOrder") and builds three
 * actors: spheres at the singularities of positive index (yellow) and of
 * negative index (cyan), and tubes along the separatrices (red). They are
 * ordinary opaque actors; the LIC mapper writes the surface depth, so they
 * composite with the LIC picture by depth.
 *
 *     overlays->SetInputData(mesh);
 *     overlays->SetInputArrayName("member");
 *     overlays->Update();            // false (and an error) on bad input
 *     overlays->AddToRenderer(renderer);
 *
 * @sa vtkNRoSySurfaceLICMapper vtkNRoSySingularities vtkNRoSySeparatrices
 */
#ifndef vtkNRoSySurfaceLICOverlays_h
#define vtkNRoSySurfaceLICOverlays_h

#include "TensorScopeRenderingNRoSyLICModule.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

class vtkActor;
class vtkPolyData;
class vtkRenderer;

class TENSORSCOPERENDERINGNROSYLIC_EXPORT vtkNRoSySurfaceLICOverlays : public vtkObject
{
public:
  static vtkNRoSySurfaceLICOverlays* New();
  vtkTypeMacro(vtkNRoSySurfaceLICOverlays, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The surface with the field (as for vtkNRoSySurfaceLICMapper). */
  void SetInputData(vtkPolyData* input);
  vtkPolyData* GetInput();
  ///@}

  ///@{
  /** Name of the member-vector point array; null (default): the active vectors. */
  vtkSetStringMacro(InputArrayName);
  vtkGetStringMacro(InputArrayName);
  ///@}

  ///@{
  /** Order N; 0 (default) takes field data "RoSyOrder". */
  vtkSetMacro(Order, int);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /** Sphere radius; 0 (default): 1.2% of the input's bounding-box diagonal. */
  vtkSetClampMacro(SphereRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SphereRadius, double);
  ///@}

  ///@{
  /** Tube radius; 0 (default): 0.3% of the bounding-box diagonal. */
  vtkSetClampMacro(TubeRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TubeRadius, double);
  ///@}

  ///@{
  /** Draw the separatrices. Default on. */
  vtkSetMacro(Separatrices, bool);
  vtkGetMacro(Separatrices, bool);
  vtkBooleanMacro(Separatrices, bool);
  ///@}

  ///@{
  /** Maximum separatrix length in bounding-box diagonals (vtkNRoSySeparatrices). Default 1. */
  vtkSetClampMacro(SeparatrixMaximumLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SeparatrixMaximumLength, double);
  ///@}

  /** Computes singularities, separatrices and the actors; false (error) on bad input. */
  bool Update();

  /** Adds the three actors to @p ren (after Update). */
  void AddToRenderer(vtkRenderer* ren);

  ///@{
  /** The actors: positive (yellow) and negative (cyan) singularities, separatrices (red). */
  vtkActor* GetPositiveSingularityActor();
  vtkActor* GetNegativeSingularityActor();
  vtkActor* GetSeparatrixActor();
  ///@}

  ///@{
  /** Counts of the last Update. */
  vtkGetMacro(NumberOfPositiveSingularities, int);
  vtkGetMacro(NumberOfNegativeSingularities, int);
  vtkGetMacro(NumberOfSeparatrices, int);
  ///@}

protected:
  vtkNRoSySurfaceLICOverlays();
  ~vtkNRoSySurfaceLICOverlays() override;

  vtkSmartPointer<vtkPolyData> Input;
  char* InputArrayName = nullptr;
  int Order = 0;
  double SphereRadius = 0.0;
  double TubeRadius = 0.0;
  bool Separatrices = true;
  double SeparatrixMaximumLength = 1.0;
  int NumberOfPositiveSingularities = 0;
  int NumberOfNegativeSingularities = 0;
  int NumberOfSeparatrices = 0;
  vtkSmartPointer<vtkActor> Positive, Negative, SeparatrixTubes;

private:
  vtkNRoSySurfaceLICOverlays(const vtkNRoSySurfaceLICOverlays&) = delete;
  void operator=(const vtkNRoSySurfaceLICOverlays&) = delete;
};

#endif
