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
# inlining); it is third-party code, so the suppression is confined to the one file including it.
set_source_files_properties(schema_validation.cpp PROPERTIES COMPILE_OPTIONS -Wno-restrict)
