# analysis: campaigns (Monte Carlo, sweeps): samplers, the campaign run with its journal and
# resume, statistics; the probabilistic kinds (rare events, Sobol indices) through OpenTURNS.
# Cases and model evaluations run on the engine.
tumbledock_add_library(analysis
  SOURCES sampling.cpp campaign.cpp case_journal.cpp statistics.cpp diagnosis_json.cpp
          unit_model_ot.cpp reliability.cpp sensitivity.cpp
  DEPS tumbledock::scenario tumbledock::engine tumbledock::random123 Boost::boost
       nlohmann_json::nlohmann_json tumbledock::openturns)
