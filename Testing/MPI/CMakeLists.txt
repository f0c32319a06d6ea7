# MPI tests: pvbatch on 2 ranks (mpirun --oversubscribe, allowed as root),
# label "mpi". Test names start with "MPI.".
#
#   MPI.RateOfStrainGhosts  RateOfStrainTensor over 2 pieces == serial at every
#                           point, the piece boundary plane included (the
#                           filter's extra ghost level); .pvti round trip
#   MPI.Surfaces            Neutral/Traceless Surface over 2 pieces == serial
#                           triangles (ghost cells skipped, no duplicates)
#   MPI.Hyperstreamlines    lines handed over between the pieces == serial
#                           lines (bit for bit on image data), seeds on rank 0
#   MPI.TensorSmoothing     TensorSmoothing over 2 pieces == serial on every
#                           owned point (ceil(Cutoff s) ghost levels), NaN
#                           holes across the piece boundary, counts once
find_program(TENSORSCOPE_PVBATCH NAMES pvbatch
  HINTS "${ParaView_PREFIX_PATH}/bin" "${ParaView_PREFIX_PATH}/${CMAKE_INSTALL_BINDIR}"
  DOC "pvbatch used by the ParaView tests")
find_program(TENSORSCOPE_MPIEXEC NAMES mpirun mpiexec
  DOC "MPI launcher of the MPI tests (Open MPI's options are used)")
if (NOT TENSORSCOPE_PVBATCH OR NOT TENSORSCOPE_MPIEXEC OR NOT TENSORSCOPE_WRAP_PYTHON)
  message(STATUS "TensorScope: pvbatch, mpirun or the Python wrapping missing; MPI tests disabled")
  return ()
endif ()

set(_mpi_environment ${TENSORSCOPE_TEST_ENVIRONMENT}
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# tensorscope_add_mpi_test(<name> <script.py>): pvbatch on 2 ranks.
function (tensorscope_add_mpi_test name script)
  add_test(NAME "${name}"
    COMMAND "${TENSORSCOPE_MPIEXEC}" --allow-run-as-root --oversubscribe -np 2
            "${TENSORSCOPE_PVBATCH}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
  set_tests_properties("${name}" PROPERTIES
    ENVIRONMENT "${_mpi_environment}"
    LABELS "mpi;paraview"
    SKIP_RETURN_CODE 125
    TIMEOUT 600
    PROCESSORS 2
    REQUIRED_FILES "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/TensorScope/TensorScope.so")
endfunction ()

tensorscope_add_mpi_test(MPI.RateOfStrainGhosts test_mpi_rate_of_strain.py)
tensorscope_add_mpi_test(MPI.DegenerateCurves test_mpi_degenerate.py)
tensorscope_add_mpi_test(MPI.Surfaces test_mpi_surfaces.py)
tensorscope_add_mpi_test(MPI.Hyperstreamlines test_mpi_hyperstreamlines.py)
tensorscope_add_mpi_test(MPI.TensorSmoothing test_mpi_smoothing.py)
