# Exact reference engine.
