# Robustness properties (issue 3).
