"""Where the script tests find reference files: the copy vendored in tests/data, else the shared folder
(the rule of tests/test_data.hpp); a check whose files are in neither skips with exit 77 (ctest's
SKIP_RETURN_CODE), naming the folder and how to provide it, or fails when VALSALVA_REQUIRE_SHARED=1
(.ci/run sets it where the shared folder exists)."""

import os
import sys

SKIP = 77
VENDORED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


def find(rel, shared):
    """`rel` (a path inside the shared folder) in tests/data, else in `shared`; None when neither has it."""
    for d in (VENDORED, shared):
        p = os.path.join(d, rel)
        if os.path.exists(p):
            return p
    return None


def required():
    return os.environ.get("VALSALVA_REQUIRE_SHARED") == "1"


def shared_folder(shared):
    """The shared folder, and how to provide it."""
    there = "" if os.path.isdir(shared) else " (no such folder)"
    return ("the shared folder %s%s; put the shared reference folder beside the clone as ../shared or "
            "configure with cmake -DVALSALVA_SHARED_DIR=/path/to/shared" % (shared, there))


def how_to_provide(what, shared):
    return "%s: not vendored in tests/data (see tests/data/SOURCES.md) and not in %s" % (what, shared_folder(shared))


def skip(message):
    """Ends the check as skipped (failed when the shared folder is required)."""
    print(("FAIL: " if required() else "SKIP: ") + message)
    sys.exit(1 if required() else SKIP)


def require(rel, shared):
    """The path of `rel`, or the check ends as skipped."""
    p = find(rel, shared)
    if p is None:
        skip(how_to_provide(rel, shared))
    return p


class Files:
    """The files of a check over many: the path of each one found, the others named for the skip."""

    def __init__(self, shared):
        self.shared, self.found, self.missing = shared, [], []

    def __call__(self, rel):
        p = find(rel, self.shared)
        (self.missing if p is None else self.found).append(rel)
        return p

    def skip_unless_complete(self):
        if self.missing:
            skip("checked %d of %d files; %s" % (len(self.found), len(self.found) + len(self.missing),
                                                 how_to_provide(", ".join(self.missing), self.shared)))
