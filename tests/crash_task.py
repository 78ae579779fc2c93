"""A command for tests/test_workers.py: by default it kills its process (a worker that dies);
``--print-env NAME`` prints an environment variable instead."""

import os
import sys


def main(argv):
    if argv[:1] == ["--print-env"]:
        print(os.environ.get(argv[1], ""))
        return 0
    sys.stdout.flush()
    os._exit(9)
