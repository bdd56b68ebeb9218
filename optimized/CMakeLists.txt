# Optimised double engine (issue 4).
