# Optimised engine bench (issue 4).
