# schema: strict JSON reading and JSON Schema validation of studies and reports. The schemas are
# embedded in the binary so that the tool validates without locating files.
file(READ ${PROJECT_SOURCE_DIR}/schemas/study.schema.json STUDY_SCHEMA_TEXT)
file(READ ${PROJECT_SOURCE_DIR}/schemas/report.schema.json REPORT_SCHEMA_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/schemas/study.schema.json ${PROJECT_SOURCE_DIR}/schemas/report.schema.json)
configure_file(embedded_schemas.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/schema/embedded_schemas.h @ONLY)

tumbledock_add_library(schema
  SOURCES json_io.cpp schema_validation.cpp
  DEPS tumbledock::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS valijson)
target_include_directories(tumbledock_schema PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# GCC 12 reports a false -Wrestrict inside valijson's json_pointer.hpp (std::string::replace after
# inlining), and with the precompiled header a false -Wstringop-overflow there too (a memcpy bound
# "between 2^63+2 and 2^64-1" in std::string::replace, json_pointer.hpp:36, and in operator+ of
# validation_visitor.hpp:1136); without that one GCC reports the same memcpy as -Warray-bounds
# ("pointer overflow"). It is third-party code, so the suppressions are confined to the one file
# including it.
set_source_files_properties(schema_validation.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-restrict;-Wno-stringop-overflow;-Wno-array-bounds")
