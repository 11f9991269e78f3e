# study: a study file's JSON → schema check → the typed settings of the layers below; the only
# place studies are parsed.
tumbledock_add_library(study
  SOURCES study_kinds.cpp study_reader.cpp simulation_reader.cpp campaign_spec.cpp search_spec.cpp
          feasibility_spec.cpp boundary_spec.cpp feasibility_parts.cpp probabilistic_spec.cpp
          study.cpp
  DEPS tumbledock::schema tumbledock::analysis tumbledock::search tumbledock::boundary
       tumbledock::feasibility nlohmann_json::nlohmann_json)
