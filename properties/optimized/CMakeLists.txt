# Optimised engine properties (issue 4).
