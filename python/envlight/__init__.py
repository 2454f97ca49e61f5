"""envlight: SH baking of environment maps and anisotropic occlusion, on numpy arrays.

envlight.sh       projection, irradiance, rotation, windowing; sh.json models (load, save)
envlight.bake     an environment (file or array) to an envlight.sh.Model with its report
envlight.occlusion  per-vertex anisotropic occlusion of a mesh given as arrays
envlight.load_environment  an environment map read as `envlight bake` reads it

Errors are envlight.Error (UsageError, InputError) with the messages of the command line.
See docs/python.md.
"""

from ._errors import Error, InputError, UsageError
from ._envlight import __version__, bake, load_environment, occlusion
from . import sh

__all__ = ["Error", "InputError", "UsageError", "__version__", "bake", "load_environment", "occlusion", "sh"]
