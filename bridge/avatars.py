"""Which avatar a command works with: a user's ``--avatar`` file or the built-in default."""
from __future__ import annotations

from pathlib import Path

from posebridge.core.skeleton import Skeleton, default_skeleton
from posebridge.protocols.vrm import Avatar, load_avatar

#: The mannequin VRM 1.0 that ships with posebridge, generated from the default skeleton by
#: ``protocols/mannequin.py`` (``python -m protocols.mannequin bridge/data/mannequin.vrm``).
DEFAULT_AVATAR = Path(__file__).with_name("data") / "mannequin.vrm"


def resolve(avatar: str | None) -> tuple[Skeleton, Avatar | None]:
    """(skeleton, loaded avatar or None). ``None`` → the default skeleton, no avatar file."""
    if avatar is None:
        return default_skeleton(), None
    a = load_avatar(avatar)
    return a.skeleton, a


def avatar_file(avatar: str | None) -> Path | None:
    """The .vrm to show in the viewer: the user's, else the bundled mannequin (if built)."""
    if avatar is not None:
        return Path(avatar)
    return DEFAULT_AVATAR if DEFAULT_AVATAR.exists() else None
