"""``python -m conjunct ...`` = the ``conjunct`` program."""

from conjunct.cli.main import run

run()
