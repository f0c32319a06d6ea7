/**
 * @class   vtkNRoSyTopologyEditor
 * @brief   singularity pair cancellation and singularity movement on an N-RoSy field (thesis 3.3.2)
 *
 * Input: a vtkPolyData of triangles with a 3-component point array of member
 * vectors (input array 0, default the active vectors; length = strength) and
 * the order N (Order, or field data "RoSyOrder" when Order is 0).
 *
 * Operation CANCEL_PAIR removes a +1/N and a -1/N singularity; MOVE moves one
 * first-order singularity to the triangle nearest to Target. Singularities
 * are chosen by id (SingularityIds: the index in the output order of
 * vtkNRoSySingularities, i.e. triangle order) or, with SelectByPosition, as
 * the singularities nearest to PositionA / PositionB.
 *
 * The edit (tsNRoSyTopologyEdit.h). Region (default CONLEY_THEN_RINGS):
 * CONLEY, the isolating block of thesis 3.3.2 (forward flow region of the
 * +1/N member, turned into a source, intersected with the backward flow
 * region of the other member or of the target, on the representation
 * vector field; neighbourhoods of ConleyMaximumNeighbourhood down to
 * ConleyMinimumNeighbourhood rings), used only when it holds the pair and
 * no other singularity; RINGS, a region of triangles around the shortest
 * path between the two triangles, not touching any other singularity,
 * grown ring by ring (MinimumRings..MaximumRings); CONLEY_THEN_RINGS tries
 * the Conley region and falls back to the rings. Inside the region the
 * field is relaxed with the boundary fixed (and, for a move, a singular
 * element at the target); the exact singularity extraction then checks that
 * exactly the intended change happened.
 *
 * Output: the input with the edited field in the same array; field data
 * "EditSucceeded" (1/0), "EditMessage", "EditRegionTriangles",
 * "EditRegionUsed" (1 Conley, 2 rings, 0 none) and "EditRegionName"
 * ("Conley", "Rings" or "None"). A failed edit
 * (verification failed for every region) outputs the input field bit for bit
 * with EditSucceeded = 0 and a warning. Bad input (vtkErrorMacro, empty
 * output): mesh errors, missing field, ids out of range, no singularities.
 *
 * @sa vtkNRoSyRelaxation vtkNRoSySingularities
 */
#ifndef vtkNRoSyTopologyEditor_h
#define vtkNRoSyTopologyEditor_h

#include "TensorScopeFiltersNRoSyDesignModule.h"
#include "vtkPolyDataAlgorithm.h"

class TENSORSCOPEFILTERSNROSYDESIGN_EXPORT vtkNRoSyTopologyEditor : public vtkPolyDataAlgorithm
{
public:
  static vtkNRoSyTopologyEditor* New();
  vtkTypeMacro(vtkNRoSyTopologyEditor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OperationType
  {
    CANCEL_PAIR = 0,
    MOVE = 1
  };

  ///@{
  /** CANCEL_PAIR (default) or MOVE. */
  vtkSetClampMacro(Operation, int, CANCEL_PAIR, MOVE);
  vtkGetMacro(Operation, int);
  void SetOperationToCancelPair() { this->SetOperation(CANCEL_PAIR); }
  void SetOperationToMove() { this->SetOperation(MOVE); }
  ///@}

  ///@{
  /** Order N; 0 (default): field data "RoSyOrder". */
  vtkSetClampMacro(Order, int, 0, 64);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /** Singularity ids (pair for CANCEL_PAIR; the first for MOVE). Default (0, 1). */
  vtkSetVector2Macro(SingularityIds, int);
  vtkGetVector2Macro(SingularityIds, int);
  ///@}

  ///@{
  /** Select by PositionA / PositionB instead of ids. Default off. */
  vtkSetMacro(SelectByPosition, bool);
  vtkGetMacro(SelectByPosition, bool);
  vtkBooleanMacro(SelectByPosition, bool);
  vtkSetVector3Macro(PositionA, double);
  vtkGetVector3Macro(PositionA, double);
  vtkSetVector3Macro(PositionB, double);
  vtkGetVector3Macro(PositionB, double);
  ///@}

  ///@{
  /** Target point of MOVE. Default (0, 0, 0). */
  vtkSetVector3Macro(Target, double);
  vtkGetVector3Macro(Target, double);
  ///@}

  enum RegionType
  {
    CONLEY = 1,
    RINGS = 2,
    CONLEY_THEN_RINGS = 3
  };

  ///@{
  /** Edit region: CONLEY, RINGS or CONLEY_THEN_RINGS (default). */
  vtkSetClampMacro(Region, int, CONLEY, CONLEY_THEN_RINGS);
  vtkGetMacro(Region, int);
  void SetRegionToConley() { this->SetRegion(CONLEY); }
  void SetRegionToRings() { this->SetRegion(RINGS); }
  void SetRegionToConleyThenRings() { this->SetRegion(CONLEY_THEN_RINGS); }
  ///@}

  ///@{
  /** Neighbourhood ring counts of the Conley region (tried from the
   * largest down). Defaults 1 and 8. */
  vtkSetClampMacro(ConleyMinimumNeighbourhood, int, 0, 1000);
  vtkGetMacro(ConleyMinimumNeighbourhood, int);
  vtkSetClampMacro(ConleyMaximumNeighbourhood, int, 0, 1000);
  vtkGetMacro(ConleyMaximumNeighbourhood, int);
  ///@}

  ///@{
  /** Ring counts of the region around the path. Defaults 1 and 8. */
  vtkSetClampMacro(MinimumRings, int, 0, 1000);
  vtkGetMacro(MinimumRings, int);
  vtkSetClampMacro(MaximumRings, int, 0, 1000);
  vtkGetMacro(MaximumRings, int);
  ///@}

protected:
  vtkNRoSyTopologyEditor();
  ~vtkNRoSyTopologyEditor() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Operation = CANCEL_PAIR;
  int Order = 0;
  int SingularityIds[2] = { 0, 1 };
  bool SelectByPosition = false;
  double PositionA[3] = { 0, 0, 0 };
  double PositionB[3] = { 0, 0, 0 };
  double Target[3] = { 0, 0, 0 };
  int Region = CONLEY_THEN_RINGS;
  int ConleyMinimumNeighbourhood = 1;
  int ConleyMaximumNeighbourhood = 8;
  int MinimumRings = 1;
  int MaximumRings = 8;

private:
  vtkNRoSyTopologyEditor(const vtkNRoSyTopologyEditor&) = delete;
  void operator=(const vtkNRoSyTopologyEditor&) = delete;
};

#endif
