# tabular: an output folder's journal (cases.jsonl, evaluations.jsonl) as one columnar table, in
# memory (the Python module) or streamed to HDF5 and CSV (`tumbledock export`).
set(_tabular_sources record_columns.cpp column_units.cpp journal_table.cpp csv_writer.cpp
    table_export.cpp)
if(TUMBLEDOCK_WITH_HDF5)
  list(APPEND _tabular_sources hdf5_writer.cpp)
else()
  list(APPEND _tabular_sources hdf5_absent.cpp)
endif()
tumbledock_add_library(tabular
  SOURCES ${_tabular_sources}
  DEPS tumbledock::core nlohmann_json::nlohmann_json)
if(TUMBLEDOCK_WITH_HDF5)
  target_link_libraries(tumbledock_tabular PRIVATE HDF5::HDF5)
  target_compile_definitions(tumbledock_tabular PRIVATE TUMBLEDOCK_HAVE_HDF5)
endif()
