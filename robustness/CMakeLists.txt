# (r,s)-robustness library (issue 3).
