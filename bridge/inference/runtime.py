"""onnxruntime sessions: threads, spinning off, execution provider selection."""
from __future__ import annotations

from pathlib import Path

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


def make_session(path: str | Path, provider: str = "cpu", threads: int | None = None) -> ort.InferenceSession:
    """An InferenceSession for ``path`` on ``provider`` (CPU kept as the fallback for unsupported nodes).

    The installed models hold only the outputs posebridge reads (``models.install_models`` prunes
    them once), so loading needs no ``onnx``. Spinning is off: the detector and landmark sessions
    share the cores and spinning threads of one starve the other (measured on 2 cores).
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
    return ort.InferenceSession(str(path), so, providers=providers)
