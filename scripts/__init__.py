"""Scripts that print the numbers of the docs (each runs on its own: ``python scripts/X.py``)."""
