tumbledock_add_test(study_test SOURCES study_test.cpp DEPS tumbledock::study)
# Integer reading: range checks on the value as written, before any cast.
tumbledock_add_test(study_reader_test SOURCES study_reader_test.cpp DEPS tumbledock::study)
# The table of study kinds and the section rules it implies (no simulation runs).
tumbledock_add_test(study_kinds_test SOURCES study_kinds_test.cpp DEPS tumbledock::study)
# The schema's "default" keywords against what minimal studies resolve, both ways.
tumbledock_add_test(defaults_test SOURCES defaults_test.cpp DEPS tumbledock::study)
