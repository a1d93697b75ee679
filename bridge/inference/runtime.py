"""onnxruntime sessions: threads, spinning off, execution provider selection."""
from __future__ import annotations

from pathlib import Path

import onnx
import onnxruntime as ort

#: ``--provider`` names → onnxruntime execution providers.
PROVIDERS: dict[str, str] = {
    "cpu": "CPUExecutionProvider",
    "cuda": "CUDAExecutionProvider",
    "tensorrt": "TensorrtExecutionProvider",
    "coreml": "CoreMLExecutionProvider",
    "directml": "DmlExecutionProvider",
    "openvino": "OpenVINOExecutionProvider",
}


def available_providers() -> list[str]:
    """The ``--provider`` names the installed onnxruntime can run."""
    have = set(ort.get_available_providers())
    return [k for k, v in PROVIDERS.items() if v in have]


def prune_outputs(model: onnx.ModelProto, keep: list[str]) -> onnx.ModelProto:
    """Drop graph outputs not in ``keep`` and every node/initializer only they needed.

    onnxruntime runs the whole graph whatever is fetched; the landmark model's segmentation decoder
    (a 256×256 map nobody here reads) is worth skipping.
    """
    g = model.graph
    missing = set(keep) - {o.name for o in g.output}
    if missing:
        raise ValueError(f"model has no outputs {sorted(missing)}")
    needed = set(keep)
    live = []
    for node in reversed(g.node):
        if any(o in needed for o in node.output):
            live.append(node)
            needed.update(i for i in node.input if i)
    live.reverse()
    outputs = [o for o in g.output if o.name in keep]
    inits = [t for t in g.initializer if t.name in needed]
    del g.node[:]
    g.node.extend(live)
    del g.output[:]
    g.output.extend(outputs)
    del g.initializer[:]
    g.initializer.extend(inits)
    return model


def make_session(path: str | Path, provider: str = "cpu", threads: int | None = None,
                 outputs: list[str] | None = None) -> ort.InferenceSession:
    """An InferenceSession for ``path`` on ``provider`` (CPU kept as the fallback for unsupported nodes).

    ``outputs``: keep only these graph outputs (see :func:`prune_outputs`). Spinning is off: the
    detector and landmark sessions share the cores and spinning threads of one starve the other
    (measured on 2 cores).
    """
    key = provider.lower()
    if key not in PROVIDERS:
        raise ValueError(f"unknown provider {provider!r}; choose one of: {', '.join(PROVIDERS)}")
    if key not in available_providers():
        raise ValueError(f"provider {provider!r} is not available in this onnxruntime "
                         f"(available: {', '.join(available_providers())})")
    so = ort.SessionOptions()
    so.log_severity_level = 3
    so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    so.add_session_config_entry("session.intra_op.allow_spinning", "0")
    so.add_session_config_entry("session.inter_op.allow_spinning", "0")
    so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    so.inter_op_num_threads = 1
    if threads:
        so.intra_op_num_threads = int(threads)
    providers = [PROVIDERS[key]] + (["CPUExecutionProvider"] if key != "cpu" else [])
    if outputs is None:
        return ort.InferenceSession(str(path), so, providers=providers)
    model = prune_outputs(onnx.load(str(path)), outputs)
    return ort.InferenceSession(model.SerializeToString(), so, providers=providers)
