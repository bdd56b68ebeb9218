# Unit tests of the exact engine.
