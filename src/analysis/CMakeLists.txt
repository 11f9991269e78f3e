# analysis: campaigns (Monte Carlo, sweeps): samplers, the campaign run with its journal and
# resume, statistics. Cases run on the engine.
tumbledock_add_library(analysis
  SOURCES sampling.cpp campaign.cpp statistics.cpp diagnosis_json.cpp
  DEPS tumbledock::scenario tumbledock::engine tumbledock::random123 Boost::boost
       nlohmann_json::nlohmann_json)
