# Robustness tests (issue 3).
