# A standalone user of the installed tumbledock package (tests/CMakeLists.txt runs it as
# install_consumer_test through run_consumer.cmake):
#   cmake -S tests/consumer -B <dir> -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.25)
project(tumbledock_consumer LANGUAGES CXX)

find_package(tumbledock 0.1 CONFIG REQUIRED)

# The nominal docking run through tumbledock::sim (C++20 comes with the package's targets).
add_executable(tumbledock_consumer main.cpp)
target_link_libraries(tumbledock_consumer PRIVATE tumbledock::sim)

# The whole package: one translation unit including every installed header, linked with every
# exported library, so that a header, an include path or a dependency missing from the package
# fails here even for the libraries the run above does not use.
get_directory_property(imported IMPORTED_TARGETS)
set(libraries "")
foreach(target IN LISTS imported)
  if(target MATCHES "^tumbledock::")
    get_target_property(type ${target} TYPE)
    if(NOT type STREQUAL "EXECUTABLE")
      list(APPEND libraries ${target})
    endif()
  endif()
endforeach()
file(GLOB_RECURSE headers RELATIVE ${tumbledock_INCLUDE_DIR} ${tumbledock_INCLUDE_DIR}/*.h)
list(SORT headers)
set(all_headers "")
foreach(header IN LISTS headers)
  string(APPEND all_headers "#include \"${header}\"\n")
endforeach()
file(CONFIGURE OUTPUT all_headers.cpp CONTENT "@all_headers@int main() { return 0; }\n" @ONLY)
add_executable(tumbledock_consumer_all ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp)
target_link_libraries(tumbledock_consumer_all PRIVATE ${libraries})
list(LENGTH libraries n_libraries)
list(LENGTH headers n_headers)
message(STATUS "tumbledock ${tumbledock_VERSION} from ${tumbledock_DIR}: ${n_libraries} libraries, "
               "${n_headers} headers")
