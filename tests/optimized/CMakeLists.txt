# Optimised engine tests (issue 4).
