# Omniscient malicious agents (docs/adversaries.md): strategies that read
# the exact state before every step, the runner that freezes an attack into
# a scripted scenario, and the construction of the proof of NecSufSynch from
# a robustness certificate.
dpmsr_add_library(NAME adversaries LAYER analyses
  SOURCES attack.cc attack_run.cc attack_setup.cc kept_range.cc measures.cc necessity.cc sampling.cc scripted.cc
          gap_attack.cc proposition_attack.cc timing.cc worst_case.cc
  PUBLIC dpmsr::model dpmsr::reference dpmsr::optimized dpmsr::robustness
  PRIVATE dpmsr::trajectory fmt::fmt)
