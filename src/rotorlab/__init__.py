"""rotorlab: open rotorcraft aeromechanics analysis.

Layers (imports point downward only): ``definition`` (what the user describes),
``structure`` (the beam), ``analyses`` (user tasks returning result objects),
``cli`` (thin front end).  Units and sign conventions: :mod:`rotorlab.conventions`.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("rotorlab")
except PackageNotFoundError:  # running from a source tree that was never installed
    __version__ = "0.0.0+unknown"

#: Version of the physics: bump it whenever a change can change a computed result, so that
#: stored results (sweep stores) made by another model are not reused as this one's.
MODEL_VERSION = "1"

__all__ = ["MODEL_VERSION", "__version__"]
