# A tiny project using an installed TensorScope.
cmake_minimum_required(VERSION 3.16)
project(TensorScopeDownstream C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(TensorScope REQUIRED)
add_executable(downstream main.cxx)
target_link_libraries(downstream PRIVATE TensorScope::FiltersCore TensorScope::FiltersSources)
vtk_module_autoinit(TARGETS downstream MODULES TensorScope::FiltersCore TensorScope::FiltersSources)
