"""``python -m cvbvs.report``: assemble the book sources, or write parameters.json.

    python -m cvbvs.report assemble --results results --book book --out results/book/src
    python -m cvbvs.report parameters --config config/config.yaml -o results/book/parameters.json
"""

from __future__ import annotations

import argparse
import sys


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cvbvs.report", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    a = sub.add_parser("assemble", help="copy book/ and results/ into a Jupyter Book source")
    a.add_argument("--results", default="results", help="the pipeline's results folder")
    a.add_argument("--book", default="book", help="the hand-written book sources")
    a.add_argument("--out", default="results/book/src", help="the source tree to write")
    a.add_argument("--parameters", default=None,
                   help="parameters.json (default: RESULTS/book/parameters.json)")
    a.add_argument("--claims", default=None,
                   help="the claims' verdicts (default: RESULTS/claims.json, written by "
                        "python -m cvbvs.paper.claims)")
    a.add_argument("--paper-book", action="store_true",
                   help="the paper's book (results/book-paper): a note atop its first page "
                        "says that the complete book supersedes it")
    a.add_argument("--orbits", nargs="*", default=[], metavar="DIR",
                   help="the folders of the configured continuations (the orbits chapter "
                        "reads these only)")
    p = sub.add_parser("parameters", help="write parameters.json from a pipeline config")
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("-o", "--output", default="results/book/parameters.json")
    args = ap.parse_args(argv)
    if args.command == "assemble":
        from .assemble import assemble

        out = assemble(args.results, args.book, args.out, parameters=args.parameters,
                       claims=args.claims, paper_book=args.paper_book,
                       orbits_folders=args.orbits)
        print(f"cvbvs.report: wrote the book sources to {out}")
        return 0
    import yaml

    from ..pipeline.config import check_config
    from .parameters import write_parameters

    with open(args.config, encoding="utf-8") as fh:
        config = yaml.safe_load(fh)
    studies = {name: s.to_dict() for name, s in check_config(config).items()}
    path = write_parameters(args.output, studies)
    print(f"cvbvs.report: wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
