"""Documented deviations (compare.deviations): a report is DEVIATION only when every failing
metric is one its deviation names, for that water mode and scenario."""

from __future__ import annotations

from compare.deviations import DEVIATIONS, deviation_of


def test_native_drop_deviation_covers_only_its_metrics() -> None:
    d = deviation_of("native", "drop", ["water_fz_rms"])
    assert d is not None and d.mode == "native" and d.scenario == "drop"
    # any metric outside the list (the paths: the needles land it on time), another scenario
    # or another mode fails as before
    assert deviation_of("native", "drop", ["head_max", "water_fz_rms"]) is None
    assert deviation_of("native", "drop", ["head_max", "equilibrium_depth"]) is None
    assert deviation_of("native", "gait1", ["head_max"]) is None
    assert deviation_of("law", "drop", ["head_max"]) is None
    assert deviation_of("native", "drop", []) is None  # nothing failed: a PASS, not a deviation


def test_volume_native_drop_deviation_is_its_own() -> None:
    """The volume law's native variant has its own entry (mode "volume/native"), for the water
    force alone (its drop lands on time: a path failure is a failure); the points law's native
    entry does not cover it, and a floating-depth failure is never a deviation."""
    d = deviation_of("volume/native", "drop", ["water_fz_rms"])
    assert d is not None and d.mode == "volume/native"
    assert deviation_of("volume/native", "drop", ["head_max", "water_fz_rms"]) is None
    assert deviation_of("native", "drop", ["head_rms"]) is None  # the points law's entry
    assert deviation_of("volume/native", "drop", ["equilibrium_depth_volume"]) is None
    assert deviation_of("volume/native", "gait2", ["head_rms"]) is None


def test_the_isotropic_extension_deviates_in_its_speed_only() -> None:
    """The native ground's fixed contact shares cannot shift the load as an extending module
    does: the isotropic extension wave's speed is a deviation, its paths and every other
    isotropic crawl still fail as before."""
    d = deviation_of("ground/native", "crawl_extension_iso", ["speed_error"])
    assert d is not None and "share" in d.why
    assert deviation_of("ground/native", "crawl_extension_iso", ["head_rms", "speed_error"]) is None
    for name in ("crawl_gait1_iso", "crawl_gait2_iso", "crawl_fast_iso"):
        assert deviation_of("ground/native", name, ["speed_error"]) is None
    assert deviation_of("ground/law", "crawl_extension_iso", ["speed_error"]) is None


def test_every_deviation_says_why_and_where() -> None:
    for d in DEVIATIONS:
        assert d.metrics and len(d.why) > 40 and d.doc.startswith("docs/")
