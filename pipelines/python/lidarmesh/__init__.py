"""lidarmesh: LiDAR odometry and mesh mapping, from Python.

    import lidarmesh
    pipeline = lidarmesh.Pipeline("configs/frame_to_map.yaml")
    for points, truth in lidarmesh.KittiSequence("data", "00"):
        pose = pipeline.register_frame(points)        # 4 x 4, sensor to world
    metrics = lidarmesh.evaluate_odometry(pipeline.poses, ground_truth)

Errors are lidarmesh.ConfigError and lidarmesh.DataError (both lidarmesh.Error, a
RuntimeError), with the messages of the lidarmesh CLI.
"""

import os as _os
import sys as _sys

# The extension is loaded with RTLD_GLOBAL so that stage plugins (a YAML's `plugins:`) resolve
# their lidarmesh symbols to this module's, and register into its registries.
_flags = _sys.getdlopenflags()
_sys.setdlopenflags(_flags | _os.RTLD_GLOBAL)
try:
    from ._lidarmesh import *  # noqa: F401,F403
    from ._lidarmesh import __version__  # noqa: F401
finally:
    _sys.setdlopenflags(_flags)
