"""Reference implementations the tests and the benchmarks compare the code against.

Each is the plain, slow way of computing what ``src/rotorlab`` computes fast (no user of
rotorlab calls them): the benchmarks time them against the shipped path and the tests
check the shipped path equals them.  ``benchmarks/_record.py`` puts the repository root
on ``sys.path``, so a benchmark imports them as ``tests.reference.<module>`` like a test.
"""
