"""The benchmark runs for every registry warp (a tiny N: speed is measured by `make bench`,
never asserted in tests)."""
import mcwarp
from mcwarp import bench


def test_bench_covers_every_warp_in_both_precisions():
    rows = bench.run(log2=8, repeats=1)
    names = {(r["warp"], r["dtype"]) for r in rows}
    assert names == {(w.stem, d) for w in mcwarp.registry() for d in ("float32", "float64")}
    for r in rows:
        assert r["ns_per_point"] > 0 and r["vs_copy"] > 0
    assert "time/copy" in bench.format_table(rows)
