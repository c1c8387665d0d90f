"""Entry point of ./mrnav (run by pvbatch as a script)."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from mrnav.cli import main  # noqa: E402

if __name__ == "__main__":
    status = main(sys.argv[1:])
    # On success the script just ends: pvbatch then finalises MPI, which a
    # sys.exit would skip (mpirun reports such a rank as failed).
    if status:
        sys.exit(status)
