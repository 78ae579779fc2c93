"""A 2-D regime map: the analysed datasets of one study at many omegas stacked into one
Dataset over (omega, parameter), holding per cell the motion type, its period, the largest
Lyapunov exponent and the integration status -- what a regime map is coloured by.

The map's cells (:mod:`cvbvs.pipeline.mapcells`) keep only the per-value summaries it reads
(:data:`MAP_INPUTS`), so a map of 10^4 values is a few hundred kB.
"""

from __future__ import annotations

import json
from collections import Counter

import numpy as np

#: per-value variables of an analysed study dataset that the map keeps
MAP_VARIABLES = ("motion", "motion_period", "lyapunov_per_period", "lyapunov_converged",
                 "status", "spectrum_continuous_fraction",
                 # how long each cell ran and why it stopped (settings.stop): the run's cost
                 # and how its label was reached, kept as the per-value datasets keep them
                 "periods_integrated", "stop_reason")
#: what :func:`regime_map` reads of each analysed dataset (with the gathered one merged in)
MAP_INPUTS = MAP_VARIABLES + ("displacement_min", "displacement_max")


def name_present_ancillaries(ds) -> None:
    """CF 3.4: a variable's ``ancillary_variables`` name only variables ``ds`` has (a map and
    its cells keep a few variables of the analysed datasets; the Lyapunov interval, named
    there, stays behind)."""
    for v in ds.data_vars:
        if "ancillary_variables" in ds[v].attrs:
            kept = [a for a in ds[v].attrs["ancillary_variables"].split() if a in ds]
            ds[v].attrs["ancillary_variables"] = " ".join(kept)
            if not kept:
                del ds[v].attrs["ancillary_variables"]


def map_rows(cells) -> list:
    """The map's rows (one dataset per omega) from its cells' datasets
    (:mod:`cvbvs.pipeline.mapcells`: one per batch): the batches of an omega joined along
    the parameter, in its order, their per-value kernel seconds with them."""
    import xarray as xr

    by_omega: dict[float, list] = {}
    for ds in cells:
        by_omega.setdefault(float(ds.attrs["omega"]), []).append(ds)
    rows = []
    for parts in by_omega.values():
        if len(parts) == 1:
            rows.append(parts[0])
            continue
        parameter = parts[0].attrs["parameter"]
        row = xr.concat(parts, dim=parameter, combine_attrs="override").sortby(parameter)
        row.attrs["kernel_seconds"] = np.concatenate(
            [np.atleast_1d(p.attrs.get("kernel_seconds", np.nan)) for p in parts])
        rows.append(row)
    return rows


def regime_map(datasets) -> "xarray.Dataset":
    """Stack analysed study datasets (one per omega, same parameter values) along omega."""
    import xarray as xr

    if not datasets:
        raise ValueError("regime_map needs at least one analysed dataset")
    parameter = datasets[0].attrs["parameter"]
    ordered = sorted(datasets, key=lambda d: float(d.attrs["omega"]))
    omegas = [float(d.attrs["omega"]) for d in ordered]
    ref = ordered[0][parameter].values
    for d in ordered[1:]:
        if not np.array_equal(d[parameter].values, ref):
            raise ValueError(f"omega {d.attrs['omega']}: its {parameter} values differ from "
                             f"those at omega {omegas[0]}; a map needs one grid")
    keep = [v for v in MAP_VARIABLES if v in ordered[0].variables]
    data = {v: (("omega", parameter), np.stack([d[v].values for d in ordered])) for v in keep}
    if "lyapunov_per_period" not in data:  # run without settings.lyapunov: no estimate
        data["lyapunov_per_period"] = (("omega", parameter), np.full((len(ordered), ref.size),
                                                                     np.nan))
    amp = np.stack([(d["displacement_max"] - d["displacement_min"]).values for d in ordered])
    data["amplitude"] = (("omega", parameter, "dof"), amp)
    out = xr.Dataset(data, coords={"omega": ("omega", omegas),
                                   parameter: (parameter, ref),
                                   "dof": ("dof", ordered[0]["dof"].values)})
    for v in keep:
        out[v].attrs.update(ordered[0][v].attrs)
    name_present_ancillaries(out)
    out["amplitude"].attrs.update(long_name="peak-to-peak displacement / L over the dense "
                                            "record", units="1")
    out["omega"].attrs.update(long_name="excitation frequency omega (the profile's "
                                        "omega_unit)", units="1")
    out[parameter].attrs.update(ordered[0][parameter].attrs)
    first = ordered[0].attrs
    out.attrs.update({
        "title": f"cvbvs regime map: omega x {parameter}",
        "Conventions": "CF-1.8",
        "parameter": parameter,
        "study": first.get("study", ""),
        "profile": first.get("profile", ""),
        "settings": first.get("settings", ""),
        "motion_counts": json.dumps(motion_counts(out)),
        # integration wall time of all cells (an attribute: it differs between identical runs)
        "kernel_seconds": float(sum(np.sum(d.attrs.get("kernel_seconds", np.nan))
                                    for d in ordered)),
        **{k: first[k] for k in ("versions", "git_commit") if k in first},
    })
    return out


def motion_counts(ds) -> dict[str, int]:
    """How many cells of each motion type (by the ``motion`` flag meanings)."""
    codes = np.asarray(ds["motion"].values).ravel()
    meanings = dict(zip(np.atleast_1d(ds["motion"].attrs["flag_values"]).astype(int).tolist(),
                        str(ds["motion"].attrs["flag_meanings"]).split()))
    return dict(Counter(meanings.get(int(c), "undecided") for c in codes).most_common())
