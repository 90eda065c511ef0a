"""Gymnasium environments of the catching trial (the optional `gym` extra).

`import ndacatch` registers `ndacatch/Catch-v0` when gymnasium is installed:

    import gymnasium, ndacatch
    env = gymnasium.make("ndacatch/Catch-v0")                       # paper.toml, its paper mode
    env = gymnasium.make("ndacatch/Catch-v0", mode="predictive", observation="image")
    envs = gymnasium.make_vec("ndacatch/Catch-v0", num_envs=16, vectorization_mode="vector_entry_point")

`CatchEnv` is one trial stepped a tick at a time, `CatchVectorEnv` N trials stepped in one C++
call with the GIL released, `ScriptedCatcher(env)` the built-in phase controller as a policy
(observation in, action out). See docs/gym.md for the spaces, the reward and the termination.
The classes are imported on first use, so `import ndacatch` works without gymnasium.
"""

from __future__ import annotations

import importlib

ENV_ID = "ndacatch/Catch-v0"

_LAZY = {
    "CatchEnv": "ndacatch.envs.catch_env",
    "CatchVectorEnv": "ndacatch.envs.vector_env",
    "ScriptedCatcher": "ndacatch.envs.scripted",
    "DEFAULT_REWARDS": "ndacatch.envs.catch_task",
}

__all__ = ["ENV_ID", "register_envs", *_LAZY]


def register_envs() -> bool:
    """Register ndacatch/Catch-v0 (and its vector entry point) with gymnasium; False without gymnasium."""
    try:
        import gymnasium  # noqa: PLC0415
    except ImportError:
        return False
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="ndacatch.envs.catch_env:CatchEnv",
                           vector_entry_point="ndacatch.envs.vector_env:CatchVectorEnv")
    return True


def __getattr__(name: str):
    """The environment classes, imported when first asked for (they need gymnasium)."""
    if name not in _LAZY:
        raise AttributeError(f"module 'ndacatch.envs' has no attribute {name!r}")
    try:
        module = importlib.import_module(_LAZY[name])
    except ImportError as e:
        raise ImportError(f"ndacatch.envs.{name} needs gymnasium: pip install 'ndacatch[gym]' ({e})") from e
    return getattr(module, name)
