# Robustness bench (issue 3).
