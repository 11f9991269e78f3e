# analysis: campaigns (Monte Carlo, sweeps) — issue 4; worst-case search and boundaries follow.
# The only place OpenMP appears.
tumbledock_add_library(analysis
  SOURCES sampling.cpp campaign.cpp statistics.cpp
  DEPS tumbledock::sim OpenMP::OpenMP_CXX tumbledock::random123 Boost::boost
       nlohmann_json::nlohmann_json)
