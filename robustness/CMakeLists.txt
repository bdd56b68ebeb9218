# (r,s)-robustness (docs/robustness.md): exact decision, profile and
# certificates (robustness.h), graph formats (graph_io.h), constructions
# (constructions.h), the Lemma's implications between profile entries
# (profile_lemmas.h), the Usevitch-Panagou MILP exporter (milp.h), the
# closed-pair pseudo-Boolean exporter (opb.h), the sufficient conditions
# proved without search (sufficient_conditions.h), robustness after removing
# agents (removal.h). The SAT search links Debian's static CaDiCaL
# (libcadical-dev; cmake/FindCaDiCaL.cmake).
find_package(CaDiCaL REQUIRED)
dpmsr_add_library(NAME robustness LAYER engines
  SOURCES branch_and_bound.cc constructions.cc exhaustive_search.cc graph_io.cc local_search.cc
          milp.cc opb.cc portfolio.cc profile_lemmas.cc removal.cc robustness.cc sat_search.cc
          sufficient_conditions.cc
  PUBLIC dpmsr::model PRIVATE CaDiCaL::CaDiCaL)
