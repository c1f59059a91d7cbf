"""What every plotting script in scripts/ shares: the error exit that names the bad input,
and matplotlib on the file-only Agg backend."""

import os
import sys


def fail(message):
    """Prints `script: error: message` and exits 1 (bad input)."""
    print(f"{os.path.basename(sys.argv[0])}: error: {message}", file=sys.stderr)
    sys.exit(1)


def pyplot():
    """matplotlib's pyplot on the file-only Agg backend, imported once the inputs have been
    read, so that bad input fails at once."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt
