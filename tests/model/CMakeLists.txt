# Unit tests of the model: rationals, digraphs, scenario format, validation.
