"""Window ends: a number, a start value's name, or + - * / ( ) of those; parsed once, evaluated
per case on its start values."""

from __future__ import annotations

import math
import re

_TOKEN = re.compile(
    r"\s*(?:(?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(?P<name>[A-Za-z_][\w.:]*(?:\[\d+\])?)|(?P<op>[-+*/()]))"
)


def _tokens(text: str) -> list[tuple[str, str]]:
    pos, out = 0, []
    text = text.rstrip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise ValueError(f"cannot read {text[pos:].strip()!r} in {text!r}")
        pos = m.end()
        kind = m.lastgroup
        out.append((kind, m.group(kind)))
    return out


def parse_expression(text: str):
    """A window end: a number, a start value's name, or + - * / ( ) of those. Returns (tree, names)."""
    toks = _tokens(text)
    names: list[str] = []
    i = 0

    def peek():
        return toks[i] if i < len(toks) else (None, None)

    def take():
        nonlocal i
        i += 1
        return toks[i - 1]

    def atom():
        k, v = peek()
        if k == "num":
            take()
            return ("num", float(v))
        if k == "name":
            take()
            names.append(v)
            return ("name", v)
        if v == "(":
            take()
            e = expr()
            if peek()[1] != ")":
                raise ValueError(f"missing ')' in {text!r}")
            take()
            return e
        if v == "-":
            take()
            return ("neg", atom())
        raise ValueError(f"expected a number or a name in {text!r}")

    def left_assoc(operand, ops):
        e = operand()
        while peek()[1] in ops:
            op = take()[1]
            e = (op, e, operand())
        return e

    def term():
        return left_assoc(atom, ("*", "/"))

    def expr():
        return left_assoc(term, ("+", "-"))

    tree = expr()
    if i != len(toks):
        raise ValueError(f"unexpected {toks[i][1]!r} in {text!r}")
    return tree, names


def eval_expression(tree, values: dict[str, float]) -> float:
    k = tree[0]
    if k == "num":
        return tree[1]
    if k == "name":
        return float(values[tree[1]])
    if k == "neg":
        return -eval_expression(tree[1], values)
    a, b = eval_expression(tree[1], values), eval_expression(tree[2], values)
    return {"+": a + b, "-": a - b, "*": a * b, "/": a / b if b != 0 else math.nan}[k]
