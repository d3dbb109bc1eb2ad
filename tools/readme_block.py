"""Replace a generated table in a Markdown file: the text between
`<!-- NAME:begin -->` and `<!-- NAME:end -->`, shared by the tools that write
the README's tables."""
import sys


def replace_block(path, name, table):
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    with open(path) as f:
        text = f.read()
    if begin not in text or end not in text:
        sys.exit(f"{path}: no {begin} ... {end} markers")
    i, j = text.index(begin) + len(begin), text.index(end)
    with open(path, "w") as f:
        f.write(text[:i] + "\n" + table.rstrip("\n") + "\n" + text[j:])
