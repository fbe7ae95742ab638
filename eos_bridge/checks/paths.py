"""Output paths: checked before the work, written atomically after it (issue 9).

Every command that writes files (``eos run --trace/--plot``, ``eos jaw --plot``,
``eos reproduce --out``, and whatever comes next) calls
:func:`check_writable_file` or :func:`check_writable_dir` for each output before it
starts any work, so a path that cannot be written (``/sys/...``, ``/dev/full``, a
file where a folder goes, a read-only disk) is one line naming the option and exit
status 2, not a traceback after the run.

The outputs themselves are written by :func:`atomic_write` / :func:`atomic_open`
(one file) or through an :class:`Outputs` set (several files and folders that
belong together): each is written to a temporary name in its target's own folder
and renamed into place only when all of them are complete, so that a crash, a
Ctrl-C or a full disk leaves either the old files or the new ones, never a part.

Nothing here imports numpy or starts Prolog.
"""

from __future__ import annotations

import os
import shutil
import stat
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

from .limits import ArgumentError, clip

__all__ = ["check_writable_file", "file_kind", "check_writable_dir", "atomic_write", "atomic_open",
           "Outputs", "NotReplaceable"]


class NotReplaceable(ArgumentError):
    """An output's target exists and is not what may be renamed over (a device, a pipe...).

    Raised by :class:`Outputs` when a file is staged (before the work) and again just
    before the rename, so that a device such as ``/dev/full`` or a FIFO is never turned
    into a regular file.  Its :attr:`argument` is ``path``.
    """


def _error(flag: str, reason: str) -> ArgumentError:
    """An :class:`ArgumentError` for ``flag`` (``"--trace"`` or an API name, ``"path"``)."""
    return ArgumentError(flag.lstrip("-").replace("-", "_"), reason)


def _probe(flag: str, directory: Path, given: str) -> None:
    """Create and remove a file in ``directory``: the one sure test of writability."""
    try:
        fd, name = tempfile.mkstemp(dir=directory, prefix=".eos-probe-")
    except OSError as error:
        raise _error(flag, f"cannot be written: {error.strerror or error} in "
                           f"{clip(directory)} (got {clip(given)})") from None
    try:
        os.write(fd, b"\n")
    except OSError as error:
        raise _error(flag, f"cannot be written: {error.strerror or error} in "
                           f"{clip(directory)} (got {clip(given)})") from None
    finally:
        os.close(fd)
        os.unlink(name)


def _text(flag: str, path, what: str) -> str:
    if isinstance(path, bytes) or not isinstance(path, (str, os.PathLike)):
        raise _error(flag, f"must name a {what}, got {clip(repr(path))}")
    text = os.fspath(path)
    if not text.strip():
        raise _error(flag, f"must name a {what}, got an empty value")
    if "\0" in text:
        raise _error(flag, f"must name a {what}, got a value with a NUL character")
    return text


def _kind(path: Path) -> str:
    return file_kind(path.stat().st_mode)


def file_kind(mode: int) -> str:
    """What a file of ``os.stat`` mode ``mode`` is, when it is not a regular file, in
    the words of an error message: ``"a device"``, ``"a pipe"``, ..."""
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISFIFO(mode):
        return "a pipe"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def _existing_ancestor(flag: str, path: Path, given: str) -> Path:
    """The nearest ancestor of ``path`` that exists; it must be a directory."""
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                raise _error(flag, f"needs a directory, but {clip(parent)} is not one "
                                   f"(got {clip(given)})")
            return parent
        if parent.is_symlink():  # a dangling link
            raise _error(flag, f"needs a directory, but {clip(parent)} is a broken link "
                               f"(got {clip(given)})")
    return Path(".")  # pragma: no cover - a relative path's parents end in "."


def check_writable_file(flag: str, path) -> Path:
    """Check, before any work, that ``path`` can be written as a file; create nothing.

    Parameters
    ----------
    flag : str
        What names the path in a message: a command-line flag (``"--trace"``) or
        an argument name (``"path"``).
    path : str or os.PathLike
        The file.  Its folder must exist; the file itself need not.  An existing
        target must be a regular file (a device such as ``/dev/full`` is refused).

    Returns
    -------
    pathlib.Path

    Raises
    ------
    eos_bridge.checks.limits.ArgumentError
        (a ``ValueError``) whose ``argument`` is ``flag`` without its dashes.
    """
    given = _text(flag, path, "file")
    target = Path(given)
    if target.is_dir():
        raise _error(flag, f"must name a file, got the directory {clip(given)}")
    if target.exists() and not target.is_file():
        raise _error(flag, f"must name a regular file, got {clip(given)} ({_kind(target)})")
    _probe(flag, _parent(flag, target, given), given)
    return target


def _parent(flag: str, target: Path, given: str) -> Path:
    """``target``'s folder, which must exist and be a directory."""
    parent = target.parent
    if not parent.exists():
        _existing_ancestor(flag, target, given)  # a file where a folder goes?
        raise _error(flag, f"needs an existing directory {clip(parent)}, got {clip(given)}")
    if not parent.is_dir():
        raise _error(flag, f"needs a directory, but {clip(parent)} is not one "
                           f"(got {clip(given)})")
    return parent


def check_writable_dir(flag: str, path, *, parents: bool = False) -> Path:
    """Check, before any work, that ``path`` can be (made and) written as a folder.

    Parameters
    ----------
    flag : str
        As for :func:`check_writable_file`.
    path : str or os.PathLike
        The folder.  If it exists it must be a directory that can be written; if
        not, its parent must exist (or, with ``parents``, its nearest existing
        ancestor must be a directory) and be writable.  Nothing is created.
    parents : bool
        Whether the folder's missing parents will be made too.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    eos_bridge.checks.limits.ArgumentError
    """
    given = _text(flag, path, "directory")
    target = Path(given)
    if target.exists():
        if not target.is_dir():
            raise _error(flag, f"must name a directory, got the file {clip(given)}")
        _probe(flag, target, given)
        return target
    if target.is_symlink():
        raise _error(flag, f"must name a directory, got the broken link {clip(given)}")
    if parents:
        parent = _existing_ancestor(flag, target, given)
    else:
        parent = _parent(flag, target, given)
    _probe(flag, parent, given)
    return target


_UMASK: list[int] = []


def _umask() -> int:
    if not _UMASK:
        mask = os.umask(0o022)
        os.umask(mask)
        _UMASK.append(mask)
    return _UMASK[0]


class Outputs:
    """A set of outputs written together: staged under temporary names, renamed at the end.

    Use it as a context manager.  :meth:`file` and :meth:`directory` return the
    temporary path to write instead of the target (in the target's own folder, so
    the final rename is atomic); leaving the block normally renames every one into
    place, leaving it by an exception (a Ctrl-C included) removes them all.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> where = pathlib.Path(tempfile.mkdtemp())
    >>> with Outputs() as out:
    ...     _ = out.file(where / "a.txt").write_text("a")
    ...     _ = (out.directory(where / "figs") / "f.png").write_bytes(b"png")
    >>> sorted(p.name for p in where.iterdir()), (where / "figs" / "f.png").exists()
    (['a.txt', 'figs'], True)
    """

    def __init__(self) -> None:
        self._staged: list[tuple[Path, Path, str]] = []
        self._made: list[Path] = []

    def __enter__(self) -> "Outputs":
        return self

    def __exit__(self, kind, value, tb) -> None:
        if kind is None:
            self.commit()
        else:
            self.abort()

    def _folder(self, folder: Path) -> None:
        missing = [p for p in (folder, *folder.parents) if not p.exists()]
        for p in reversed(missing):
            p.mkdir()
            self._made.append(p)

    def file(self, target) -> Path:
        """A temporary file (created empty) that becomes ``target`` on commit.

        An existing ``target`` must be a regular file (a link to one is followed:
        the file it names is replaced); anything else is refused with
        :class:`NotReplaceable` before anything is made.
        """
        target = _through_link(Path(target))
        _replaceable(target, "file")
        self._folder(target.parent)
        fd, name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
        os.close(fd)
        self._staged.append((Path(name), target, "file"))
        return Path(name)

    def directory(self, target) -> Path:
        """A temporary folder whose files go into ``target`` on commit.

        If ``target`` does not exist the whole folder is renamed into place (the set
        appears at once); if it does, each file replaces its namesake, and each
        folder replaces its namesake whole (the old one is moved aside, then
        removed), so a folder of figures is always one run's complete set.
        """
        target = Path(target)
        _replaceable(target, "dir")
        self._folder(target.parent)
        name = tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
        self._staged.append((Path(name), target, "dir"))
        return Path(name)

    def commit(self) -> None:
        """Rename every staged output into place.

        Every target is checked again first (it may have changed during the work): if
        one is no longer a regular file (or a folder, for a folder), nothing is renamed,
        every staged output is removed and :class:`NotReplaceable` is raised.
        """
        mask = _umask()
        try:
            for tmp, target, kind in self._staged:
                _replaceable(target, kind)
                if kind == "dir" and target.is_dir():
                    for item in tmp.iterdir():
                        _replaceable(target / item.name, "dir" if item.is_dir() else "file")
        except NotReplaceable:
            self.abort()
            raise
        for tmp, target, kind in self._staged:
            if kind == "file":
                os.chmod(tmp, 0o666 & ~mask)
                os.replace(tmp, target)
            elif not target.exists():
                os.chmod(tmp, 0o777 & ~mask)
                os.rename(tmp, target)
            else:
                for item in sorted(tmp.iterdir()):
                    _replace(item, target / item.name)
                tmp.rmdir()
        self._staged.clear()
        self._made.clear()

    def abort(self) -> None:
        """Remove every staged output, and the folders made for them."""
        for tmp, _, kind in self._staged:
            if kind == "file":
                tmp.unlink(missing_ok=True)
            else:
                shutil.rmtree(tmp, ignore_errors=True)
        self._staged.clear()
        for folder in reversed(self._made):
            try:
                folder.rmdir()
            except OSError:
                pass
        self._made.clear()


def _through_link(target: Path) -> Path:
    """``target``, or the path a symbolic link ``target`` names (written through)."""
    return Path(os.path.realpath(target)) if target.is_symlink() else target


def _replaceable(target: Path, kind: str) -> None:
    """Raise :class:`NotReplaceable` unless ``target`` is missing or may be renamed over.

    A file may replace a regular file only; a folder is merged into a folder only.
    """
    try:  # a file's link was followed already; a folder may be reached through one
        mode = (os.lstat if kind == "file" else os.stat)(target).st_mode
    except FileNotFoundError:
        return
    except OSError as error:
        raise NotReplaceable("path", f"{clip(target)} cannot be examined "
                                     f"({error.strerror or error})") from None
    if kind == "file" and not stat.S_ISREG(mode):
        what = "a directory" if stat.S_ISDIR(mode) else (
            "a link" if stat.S_ISLNK(mode) else file_kind(mode))
        raise NotReplaceable("path", f"{clip(target)} exists and is {what}, not a regular "
                                     "file; it is left as it is")
    if kind == "dir" and not stat.S_ISDIR(mode):
        raise NotReplaceable("path", f"{clip(target)} exists and is not a directory; "
                                     "it is left as it is")


def _replace(item: Path, dest: Path) -> None:
    """Rename ``item`` to ``dest``; an existing folder ``dest`` is replaced whole."""
    if item.is_dir() and not item.is_symlink() and dest.is_dir() and not dest.is_symlink():
        aside = Path(tempfile.mkdtemp(dir=dest.parent, prefix=f".{dest.name}.", suffix=".old"))
        os.rename(dest, aside / dest.name)
        os.rename(item, dest)
        shutil.rmtree(aside, ignore_errors=True)
    else:
        os.replace(item, dest)


@contextmanager
def atomic_open(path, mode: str = "w", encoding: str | None = "utf-8") -> Iterator:
    """Open ``path`` for writing through a temporary file renamed into place on close.

    An exception inside the block leaves the old file (if any) untouched.
    """
    if "b" in mode:
        encoding = None
    with Outputs() as out:
        tmp = out.file(path)
        with open(tmp, mode, encoding=encoding) as handle:
            yield handle
            handle.flush()
            os.fsync(handle.fileno())


def atomic_write(path, data) -> Path:
    """Write ``data`` (``str`` as UTF-8, or ``bytes``) to ``path`` atomically; returns the path."""
    with atomic_open(path, "wb" if isinstance(data, (bytes, bytearray)) else "w") as handle:
        handle.write(data)
    return Path(path)


def write_into(directory, draw, *args) -> list:
    """Run ``draw(stage, *args)`` on a staged folder, then move what it wrote into ``directory``.

    ``draw`` writes files into the folder it is given and returns their paths (a
    list, or one path); the returned list names them in ``directory``.  If
    ``draw`` fails, nothing is left in ``directory`` (and a folder made for it
    is removed).
    """
    directory = Path(directory)
    with Outputs() as out:
        stage = out.directory(directory)
        written = draw(stage, *args)
        if isinstance(written, (str, os.PathLike)):
            written = [written]
        return [directory / Path(p).relative_to(stage) for p in written]
