"""``python -m conjunct ...`` = the ``conjunct`` program."""

from conjunct.cli.main import run

if __name__ == "__main__":
    run()
