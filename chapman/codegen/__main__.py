"""``python -m chapman.codegen generate|check`` (same commands as ``chapman generate|check``)."""

from chapman.codegen.cli import codegen_group

if __name__ == "__main__":
    codegen_group()
