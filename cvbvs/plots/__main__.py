"""Command line: ``python -m cvbvs.plots``.

    python -m cvbvs.plots list
    python -m cvbvs.plots paper fig05a results/figures/fig05a [--inputs A.nc ... | --root DIR]
    python -m cvbvs.plots figure four_panel out/stem data.nc --set value=5.5955e11
"""

from __future__ import annotations

import argparse
import json
import sys


def _value(text: str):
    try:
        return json.loads(text)
    except ValueError:
        return text


def _options(pairs):
    out = {}
    for pair in pairs or []:
        key, sep, val = pair.partition("=")
        if not sep:
            raise SystemExit(f"--set expects key=value, got {pair!r}")
        out[key] = _value(val)
    return out


def main(argv=None) -> int:
    import matplotlib

    matplotlib.use("Agg")
    from .registry import FIGURES, PAPER_FIGURES, make_figure, paper_figure

    ap = argparse.ArgumentParser(prog="python -m cvbvs.plots", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    sub.add_parser("list", help="figure kinds and the paper's figure names")
    pp = sub.add_parser("paper", help="one named figure of the paper")
    pp.add_argument("name", choices=sorted(PAPER_FIGURES))
    pp.add_argument("out_stem")
    where = pp.add_mutually_exclusive_group()
    where.add_argument("--inputs", nargs="+", metavar="NC",
                       help="its analysed datasets, in the catalogue's order (the pipeline)")
    where.add_argument("--root", help="a directory of <study>/omega<w>.nc files "
                                      "(default: results/analysed)")
    pp.add_argument("--formats", default="png,svg")
    pp.add_argument("--set", action="append", metavar="KEY=VALUE")
    fp = sub.add_parser("figure", help="one figure of a kind from dataset files")
    fp.add_argument("kind", choices=sorted(FIGURES))
    fp.add_argument("out_stem")
    fp.add_argument("datasets", nargs="+")
    fp.add_argument("--formats", default="png,svg")
    fp.add_argument("--set", action="append", metavar="KEY=VALUE")
    args = ap.parse_args(argv)
    if args.command == "list":
        for kind in sorted(FIGURES):
            print(f"kind   {kind}")
        for name, spec in PAPER_FIGURES.items():
            ins = ", ".join(f"{s}@{w:g}" for s, w in spec["inputs"])
            print(f"paper  {name:22s} {spec['kind']:20s} {ins:34s} {spec['caption']}")
        return 0
    formats = [f for f in args.formats.split(",") if f]
    if args.command == "paper":
        paper_figure(args.name, args.inputs or args.root, args.out_stem, formats,
                     **_options(args.set))
    else:
        make_figure(args.kind, *args.datasets, out_stem=args.out_stem, formats=formats,
                    **_options(args.set))
    return 0


if __name__ == "__main__":
    sys.exit(main())
