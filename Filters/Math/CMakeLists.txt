# Header-only, VTK-free C++17 on Eigen. Unit tests: Testing/Core (also
# buildable on their own, e.g. under sanitizers).
vtk_module_find_package(PACKAGE Eigen3 VERSION 3.3 FORWARD_VERSION_REQ MINOR)
vtk_module_add_module(TensorScope::Math HEADER_ONLY
  HEADERS
    tsAnalyticFlows.h
    tsBernstein.h
    tsCurvatureTensor.h
    tsCurveAssembly.h
    tsCurveSignificance.h
    tsDegenerateConstraints.h
    tsDegenerateCurves.h
    tsGaussianSmoothing.h
    tsGeometryAwareNRoSy.h
    tsHugePages.h
    tsHyperstreamline.h
    tsLocalPolynomialFit.h
    tsNRoSy.h
    tsNRoSyBasisField.h
    tsNRoSyLIC.h
    tsNRoSyLICPicture.h
    tsNRoSyRelaxation.h
    tsNRoSySeparatrices.h
    tsNRoSySingularities.h
    tsNRoSyStreamlines.h
    tsNRoSyStrokes.h
    tsNRoSyTopologyEdit.h
    tsNeutralSurface.h
    tsNoiseFloor.h
    tsProceduralMeshes.h
    tsSmoothedAggregation.h
    tsSullivanVortex.h
    tsSymmetricTensor.h
    tsTensorGlyphs.h
    tsTensorInvariants.h
    tsTriangleMesh.h)
vtk_module_link(TensorScope::Math INTERFACE Eigen3::Eigen)
# The relaxation's sparse Cholesky (cmake/tsFindCholmod.cmake): on the
# interface, so that every user of tsNRoSyRelaxation.h agrees on it.
if (TENSORSCOPE_CHOLMOD_FOUND)
  vtk_module_definitions(TensorScope::Math INTERFACE TENSORSCOPE_HAS_CHOLMOD=1)
  vtk_module_include(TensorScope::Math INTERFACE "${TENSORSCOPE_CHOLMOD_INCLUDE_DIR}")
  vtk_module_link(TensorScope::Math INTERFACE "${TENSORSCOPE_CHOLMOD_LIBRARY}")
endif ()
