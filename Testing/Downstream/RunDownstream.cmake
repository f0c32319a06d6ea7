# cmake -P script behind the Install.Downstream test.
function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif ()
  set(last_output "${out}" PARENT_SCOPE)
endfunction ()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/install")
run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
foreach (f "${prefix}/${LIBDIR}/cmake/TensorScope/TensorScopeConfig.cmake"
           "${prefix}/include/tensorscope/vtkRateOfStrainTensor.h"
           "${prefix}/include/tensorscope/tsTensorInvariants.h"
           "${prefix}/bin/tensorscope")
  if (NOT EXISTS "${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif ()
endforeach ()
if (USE_PARAVIEW AND NOT EXISTS "${prefix}/${LIBDIR}/paraview-5.11/plugins/TensorScope/TensorScope.so")
  message(FATAL_ERROR "plugin not installed")
endif ()

run("${CMAKE_COMMAND}" -S "${PROJECT_DIR}" -B "${WORK_DIR}/build"
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_PREFIX_PATH=${prefix}"
  "-DTensorScope_DIR=${prefix}/${LIBDIR}/cmake/TensorScope")
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/downstream")
message(STATUS "downstream program: ${last_output}")
if (NOT last_output MATCHES "trace of S = 0")
  message(FATAL_ERROR "unexpected downstream output: ${last_output}")
endif ()

# The installed Python package, away from the build tree.
set(ENV{PYTHONPATH} "${prefix}/${PYTHON_SITE}")
run("${PYTHON}" -c "import tensorscope, os; f = tensorscope.vtkRateOfStrainTensor(); assert tensorscope.__file__.startswith('${prefix}'), tensorscope.__file__; print('installed python OK')")
message(STATUS "${last_output}")

# The installed ParaView plugin loads in pvbatch and runs its filters.
if (USE_PARAVIEW AND PVBATCH)
  set(script "${WORK_DIR}/load_installed_plugin.py")
  file(WRITE "${script}" "
from paraview.simple import *
LoadPlugin('${prefix}/${LIBDIR}/paraview-5.11/plugins/TensorScope/TensorScope.so', remote=False, ns=globals())
s = ABCFlow(Dimensions=[8, 8, 8])
s.UpdatePipeline()
i = TensorInvariants(RateOfStrainTensor(s))
i.UpdatePipeline()
assert i.GetDataInformation().GetNumberOfPoints() == 512
print('installed plugin OK')
")
  run("${PVBATCH}" --force-offscreen-rendering "${script}")
  if (NOT last_output MATCHES "installed plugin OK")
    message(FATAL_ERROR "installed plugin: ${last_output}")
  endif ()
  message(STATUS "${last_output}")
endif ()
