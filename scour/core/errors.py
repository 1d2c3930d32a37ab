# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The two errors the command line turns into a one-line message.

CaseError: bad input, refused before anything is launched (exit code 2).
RunError: a launched job failed; the message says which side and where to look (exit 1).
"""


class CaseError(ValueError):
    """A case value or combination that cannot run; the message names the parameter."""


class RunError(RuntimeError):
    """The coupled job failed; the message says which side and where to look."""
