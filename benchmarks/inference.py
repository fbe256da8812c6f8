"""Per-transition inference time of a model bundle for batch sizes 1, 16, 64 and 256.

    python benchmarks/inference.py [--model default] [--repeats 200]

Times the planner's numpy forward pass (classifier + regressor of one category, as the learned
oracle calls them) and, in the same process, the same networks in torch (the baseline), and
prints median and p90 per transition. The paper: about 0.1 ms per query, one at a time (C++).
Ends with one JSON line.
"""

from __future__ import annotations

import argparse
import json
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np

from models.resolve import resolve_model
from models.timing import time_calls
from planner.bundle import load_bundle
from planner.network import encode_inputs
from planner.transitions import FEATURE_DIMS

BATCHES = (1, 16, 64, 256)


def torch_nets(bundle, category):
    """The bundle's two networks rebuilt in torch from the exported weights (the baseline)."""
    import torch

    from models.nets import MLPSpec

    out = []
    for kind in ("classifier", "regressor"):
        net = bundle.net(category, kind)
        spec = MLPSpec(**net.spec["arch"])
        n_in = len(net.spec["input"]["mean"])
        model = spec.build(n_in, 1 if kind == "classifier" else 7).eval()
        from models.nets import export_ops

        _, names = export_ops(model)
        state = dict(
            zip(
                model.state_dict().keys(),
                [torch.as_tensor(net.weights[k]).float() for k in names],
                strict=True,
            )
        )
        model.load_state_dict(state)
        out.append((net, model))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--model",
        default="default",
        help="a bundle folder, registered model or zoo name (models.resolve)",
    )
    ap.add_argument("--category", type=int, default=7)
    ap.add_argument("--repeats", type=int, default=200)
    ap.add_argument("--no-torch", action="store_true")
    args = ap.parse_args()
    bundle = load_bundle(resolve_model(args.model))
    k = args.category if args.category in bundle.categories else bundle.categories[0]
    rng = np.random.default_rng(0)
    res = {"model": args.model, "category": k, "batches": {}}
    tnets = None
    if not args.no_torch:
        import torch

        torch.set_num_threads(1)
        tnets = torch_nets(bundle, k)
    for b in BATCHES:
        X = rng.normal(size=(b, FEATURE_DIMS[k])) * 0.3
        t_np = time_calls(lambda X=X: bundle.predict(k, X), args.repeats) / b * 1e3
        row = {
            "numpy_median_ms": float(np.median(t_np)),
            "numpy_p90_ms": float(np.percentile(t_np, 90)),
        }
        if tnets is not None:
            import torch

            def torch_call(X=X):
                with torch.no_grad():
                    for net, model in tnets:
                        inp = net.spec["input"]
                        h = (encode_inputs(X, inp) - np.asarray(inp["mean"])) / np.asarray(
                            inp["std"]
                        )
                        model(torch.as_tensor(h, dtype=torch.float32))

            t_t = time_calls(torch_call, args.repeats) / b * 1e3
            row["torch_median_ms"] = float(np.median(t_t))
            row["torch_p90_ms"] = float(np.percentile(t_t, 90))
            row["numpy_vs_torch_ratio"] = row["numpy_median_ms"] / row["torch_median_ms"]
        res["batches"][str(b)] = row
        extra = (
            f"; torch {row['torch_median_ms']:.4f} ms (ratio numpy/torch "
            f"{row['numpy_vs_torch_ratio']:.2f})"
            if tnets is not None
            else ""
        )
        print(
            f"batch {b:4d}: numpy {row['numpy_median_ms']:.4f} ms/transition median, "
            f"p90 {row['numpy_p90_ms']:.4f}{extra}"
        )
    res["per_query_ms_batch1"] = res["batches"]["1"]["numpy_median_ms"]
    res["per_query_ms_batch64"] = res["batches"]["64"]["numpy_median_ms"]
    print(json.dumps(res))


if __name__ == "__main__":
    main()
