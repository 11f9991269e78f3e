# A journal as a typed table: column types from every row, missing cells, units, blocks.
tumbledock_add_test(tabular_record_columns_test SOURCES record_columns_test.cpp DEPS tumbledock::tabular)
