"""``python -m cvbvs.paper.claims --out results/claims.json ANALYSED.nc ...``: judge every
claim of the paper on the analysed datasets given (in the config's order of studies and
omegas) and write the verdicts as JSON (see :mod:`cvbvs.paper.claims.studies`)."""

from __future__ import annotations

import argparse
import sys

from .studies import write_verdicts


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cvbvs.paper.claims", description=__doc__)
    ap.add_argument("--out", required=True, help="the verdicts file to write (JSON)")
    ap.add_argument("analysed", nargs="*", help="analysed study datasets (.nc)")
    ap.add_argument("--orbits", nargs="*", default=[], metavar="DIR",
                    help="continuation folders (results/orbits/<name>): the jump claims are "
                         "judged again on their located folds")
    args = ap.parse_args(argv)
    path = write_verdicts(args.analysed, args.out, args.orbits)
    print(f"cvbvs.paper.claims: wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
