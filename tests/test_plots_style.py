"""cvbvs.plots.style: labels from attributes, scale notes, tick formatting, motion colours,
saving."""

from test_plots_data import synthetic_study

from cvbvs.plots import style as st


def test_label_is_a_symbol_with_its_scale_and_units():
    ds = synthetic_study()
    ds["displacement"].attrs["units"] = "m"
    assert st.label(ds, "displacement", dof="y2", exponent=-6) == "$y_2$ ($10^{-6}$ m)"
    assert st.label(ds, "velocity", dof="yb1", exponent=-3) == r"$\dot{y}_{b1}$ ($10^{-3}$)"
    assert st.label(ds, "kbN", exponent=10) == "$k_{bN}$ ($10^{10}$)"
    assert st.label(ds, "kbN") == "$k_{bN}$"  # dimensionless and unscaled: nothing added
    assert st.label(ds, "yb_vehicle") == r"$y_b(b,\tau)$"
    assert st.label(ds, "dense_time") == st.label(ds, "poincare_time") == r"$\tau$"
    for text in (st.label(ds, v, dof="y2", exponent=-6) for v in ("displacement", "velocity")):
        assert "[" not in text and "×" not in text and "kb2" not in text


def test_label_without_a_symbol_short_and_wrap():
    ds = synthetic_study()
    ds["omega_tau"].attrs.update(long_name="forcing frequency, in tau units (Omega t)")
    assert st.label(ds, "omega_tau", short=True, wrap=None) == "forcing frequency"
    wrapped = st.label(ds, "omega_tau", wrap=12)
    assert "(Omega t)" in wrapped  # never broken inside parentheses
    assert all(len(line) <= 24 for line in wrapped.splitlines())
    assert st.symbol_name(ds, "kbN") == "kbN"


def test_exponent_and_formatter():
    assert st.exponent_for([3e-6, 7.2e-6]) == -6
    assert st.exponent_for([0.5, 2.0]) == 0
    assert st.exponent_for([2.9e10, 2.06e12]) == 12
    f = st.ScaledFormatter(1e-6)
    f.set_locs([3.7540e-6, 3.7545e-6, 3.7550e-6])
    labels = [f(x) for x in (3.7540e-6, 3.7545e-6, 3.7550e-6)]
    assert labels == ["3.7540", "3.7545", "3.7550"]
    f.set_locs([0.0, 5e-6, 1e-5])
    assert [f(x) for x in (0.0, 5e-6, 1e-5)] == ["0", "5", "10"]
    f.set_locs([-1e-6, 0.0])
    assert f(-1e-6) == "\u22121"


def test_motion_colours_distinct_and_stable():
    names = ["period_1", "period_2", "period_3", "quasi_periodic", "chaotic", "unbounded",
             "undecided"]
    colours = [st.motion_colour(n) for n in names]
    assert len(set(colours)) == len(colours)
    assert st.motion_colour("period_12") == st.motion_colour("period_12")
    assert st.motion_name("period_3") == "P3" and st.motion_name("quasi_periodic") == "QP"


def test_motion_of_present_and_absent():
    ds = synthetic_study()
    assert st.motion_of(ds) is None
    ds = synthetic_study(motion=["period_1", "period_1", "period_2", "period_2", "chaotic",
                                 "unbounded"])
    codes, meaning = st.motion_of(ds)
    assert [meaning[int(c)] for c in codes][-2:] == ["chaotic", "unbounded"]
    assert st.unbounded_mask(ds).tolist() == [False] * 5 + [True]
    ds["motion"].attrs.pop("flag_meanings")
    assert st.motion_of(ds) is None


def test_unbounded_from_status():
    ds = synthetic_study(status=[0, 0, 1, 0, 0, 0])
    assert st.unbounded_mask(ds).tolist() == [False, False, True, False, False, False]


def test_value_text_and_parameter_scale():
    ds = synthetic_study()
    assert st.parameter_exponent(ds) == 10
    assert st.value_text(ds, 0).startswith("$k_{bN}$ = 2.945")
    ds = synthetic_study("n_modes")
    assert st.value_text(ds, 2) == "$n$ = 3"


def test_save_png_and_vector(tmp_path):
    fig = st.new_figure(2, 2)
    fig.add_subplot().plot([0, 1], [0, 1])
    paths = st.save(fig, tmp_path / "sub" / "figure")
    assert [p.suffix for p in paths] == [".png", ".svg"]
    assert all(p.stat().st_size > 500 for p in paths)
    assert paths[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    paths = st.save(fig, tmp_path / "f.png", formats=("pdf",))
    assert paths == [tmp_path / "f.pdf"]


def test_the_same_figure_gives_the_same_files(tmp_path):
    # no time of saving in the vector formats (matplotlib writes one unless told not to)
    def draw(stem, tagged):
        fig = st.new_figure(2, 2)
        fig.add_subplot().plot([0, 1], [0, 1])
        if tagged:
            fig.cvbvs_source = "study omega=1.95 commit=abc"
        return st.save(fig, stem, formats=("png", "svg", "pdf"))

    for tagged in (False, True):
        first = draw(tmp_path / f"a{tagged}" / "figure", tagged)
        second = draw(tmp_path / f"b{tagged}" / "figure", tagged)
        for a, b in zip(first, second):
            assert a.read_bytes() == b.read_bytes(), a.suffix


def test_styled_leaves_global_rcparams_alone():
    import matplotlib as mpl

    before = mpl.rcParams["font.size"]

    @st.styled
    def make():
        return mpl.rcParams["font.size"]

    assert make() == st.RC["font.size"]
    assert mpl.rcParams["font.size"] == before
