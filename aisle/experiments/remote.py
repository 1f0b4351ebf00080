"""The DVC remote that shares the run stores: is there one to pull from?

``dvc pull`` from a remote that does not exist (a local path on another machine, say) prints
"Everything is up to date" and exits 0 having fetched nothing. :func:`remote_trouble` asks first,
through DVC's own API, so it works for any remote type (a shared folder, SSH, S3, ...): the
default remote must be configured, exist and hold objects. ``make pull`` runs it
(``aisle experiments remote``) before ``dvc pull``; docs/pipeline.md says how a team sets one up.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["HOW", "remote_trouble"]

#: How to set a remote, in every message.
HOW = "set one with `dvc remote add -d NAME URL` (docs/pipeline.md, sharing the run stores)"


def remote_trouble(root: str | Path | None = None, config: dict | None = None) -> str | None:
    """One line saying why there is nothing to pull, or None if the default remote holds objects.

    Parameters
    ----------
    root : path, optional
        The DVC repository (default: the one holding the working directory, as ``dvc`` finds it).
    config : dict, optional
        DVC config overrides (as ``dvc.repo.Repo(config=...)`` takes them).
    """
    from dvc.repo import Repo

    with Repo(None if root is None else str(root), config=config) as repo:
        name = repo.config["core"].get("remote")
        if not name:
            return f"no default DVC remote is configured: {HOW}"
        url = repo.config["remote"].get(name, {}).get("url", "?")
        where = f"DVC remote {name!r} ({url})"
        try:
            odb = repo.cloud.get_remote_odb(name)
            if not odb.fs.exists(odb.path):
                return f"{where} does not exist or holds no run stores: {HOW}"
            if next(iter(odb.all()), None) is None:  # no object (folders alone hold nothing)
                return f"{where} is empty: nothing to pull (`make push` fills it); or {HOW}"
        except Exception as exc:  # credentials, network, a remote type without its plugin
            return f"{where} cannot be read ({type(exc).__name__}: {exc}); {HOW}"
    return None
