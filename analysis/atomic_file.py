"""An output file written whole or not at all: the text goes to a temporary file in the target's
folder and is renamed over the target, so a reader never sees half a file; on a failure (no such
folder, the target a folder, a full disk) the temporary file is removed and the OSError raised."""
import os
import tempfile


def write_atomically(path, text, newline=None):
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(path)), prefix=".velobench-", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", newline=newline) as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
