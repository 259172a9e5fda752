r"""Joint-name patterns of a layout (Isaac Lab's ``".*_HFE"`` regexes), matched in linear time.

Isaac Lab resolves ``default_joint_pos`` keys with ``re.fullmatch``. Python's ``re`` backtracks:
``(a|a)+$`` against a 40-character name takes longer than the universe, and no timeout can
interrupt it. So a key is compiled here into a small program for a Thompson/Pike machine, which
keeps the set of positions it can be in and so takes ``O(len(pattern) * len(name))`` steps for
any pattern; the result is ``re.fullmatch``'s on the subset it accepts (tested against ``re``):

- literal characters and escaped punctuation (``\.``), ``.`` (any character but a newline);
- classes ``[A-Z_]``, ``[^0-9]``, and ``\d \w \s \D \W \S`` (Unicode, as ``re``'s str patterns);
- groups ``(...)``, ``(?:...)``, alternation ``|``;
- quantifiers ``* + ?`` and ``{m}``, ``{m,}``, ``{m,n}`` (``m, n <= MAX_REPEAT``), greedy or lazy
  (a full match does not depend on which);
- ``^`` at the start and ``$`` at the end (a full match is anchored anyway).

Anything else (back-references, look-arounds, ``\b``, flags) raises :class:`PatternError`
saying what. A pattern is at most ``MAX_PATTERN`` characters and ``MAX_PROGRAM`` instructions.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

MAX_PATTERN = 512  # characters of one key
MAX_REPEAT = 64  # m and n of {m,n}
MAX_PROGRAM = 20_000  # instructions after {m,n} copies

_CLASSES: dict[str, Callable[[str], bool]] = {
    "d": str.isdecimal, "D": lambda c: not c.isdecimal(),
    "w": lambda c: c.isalnum() or c == "_", "W": lambda c: not (c.isalnum() or c == "_"),
    "s": str.isspace, "S": lambda c: not c.isspace(),
}
_ESCAPES = {"n": "\n", "t": "\t", "r": "\r", "f": "\f", "v": "\v", "a": "\a"}
_SPECIAL = set(".^$*+?{}[]\\|()")


class PatternError(ValueError):
    """A pattern outside the supported subset, or malformed; the message says what and where."""


@dataclass(frozen=True)
class NamePattern:
    """A compiled pattern: ``fullmatch(name)`` as ``re.fullmatch(pattern, name)`` would say."""

    pattern: str
    program: tuple[tuple, ...]

    def fullmatch(self, name: str) -> bool:
        """True when the whole of ``name`` matches (Pike machine; no backtracking)."""
        states = self._closure({0})
        for c in name:
            step = set()
            for pc in states:
                op = self.program[pc]
                if op[0] == "char" and op[1](c):
                    step.add(pc + 1)
            if not step:
                return False
            states = self._closure(step)
        return any(self.program[pc][0] == "match" for pc in states)

    def _closure(self, pcs: set[int]) -> set[int]:
        out, stack = set(), list(pcs)
        while stack:
            pc = stack.pop()
            if pc in out:
                continue
            out.add(pc)
            op = self.program[pc]
            if op[0] == "jump":
                stack.append(op[1])
            elif op[0] == "split":
                stack.extend((op[1], op[2]))
        return out


def compile_pattern(pattern: str) -> NamePattern:
    """Compile ``pattern`` (see the module docstring); PatternError when it is outside the subset."""
    if len(pattern) > MAX_PATTERN:
        raise PatternError(f"{len(pattern)} characters, over the limit of {MAX_PATTERN}")
    parser = _Parser(pattern)
    node = parser.parse()
    program: list[tuple] = []
    _emit(node, program)
    program.append(("match",))
    return NamePattern(pattern, tuple(program))


# ----------------------------------------------------------------------------- parsing to a tree
# Nodes: ("char", predicate), ("cat", [nodes]), ("alt", [nodes]), ("repeat", node, min, max|None)
class _Parser:
    def __init__(self, text: str):
        self.text, self.pos, self.size = text, 0, 0

    def parse(self):
        if self.text.startswith("^"):
            self.pos = 1
        node = self.alternation()
        if self.pos < len(self.text):
            raise PatternError(f"unbalanced ')' at character {self.pos + 1}")
        return node

    def peek(self) -> str | None:
        return self.text[self.pos] if self.pos < len(self.text) else None

    def alternation(self):
        branches = [self.concatenation()]
        while self.peek() == "|":
            self.pos += 1
            branches.append(self.concatenation())
        return branches[0] if len(branches) == 1 else ("alt", branches)

    def concatenation(self):
        items = []
        while self.peek() not in (None, "|", ")"):
            if self.peek() == "$":
                if self.pos == len(self.text) - 1:
                    self.pos += 1
                    break
                raise PatternError(f"'$' inside the pattern (character {self.pos + 1}); only at its end")
            items.append(self.quantified(self.atom()))
        return ("cat", items)

    def atom(self):
        c, start = self.text[self.pos], self.pos
        self.pos += 1
        if c == "(":
            if self.text.startswith("?:", self.pos):
                self.pos += 2
            elif self.peek() == "?":
                raise PatternError(f"'(?' at character {start + 1}: look-arounds, flags and named groups "
                                   "are not supported")
            node = self.alternation()
            if self.peek() != ")":
                raise PatternError(f"'(' at character {start + 1} is never closed")
            self.pos += 1
            return node
        if c == "[":
            return ("char", self.char_class(start))
        if c == ".":
            return ("char", lambda x: x != "\n")
        if c == "\\":
            return ("char", self.escape(start))
        if c in "*+?{":
            raise PatternError(f"'{c}' at character {start + 1} repeats nothing")
        if c == "^":
            raise PatternError(f"'^' inside the pattern (character {start + 1}); only at its start")
        return ("char", _literal(c))

    def escape(self, start: int) -> Callable[[str], bool]:
        c = self.peek()
        if c is None:
            raise PatternError("a trailing backslash")
        self.pos += 1
        if c in _CLASSES:
            return _CLASSES[c]
        if c in _ESCAPES:
            return _literal(_ESCAPES[c])
        if c in _SPECIAL or not (c.isalnum() or c == "_"):
            return _literal(c)
        raise PatternError(f"'\\{c}' at character {start + 1} is not supported (back-references, "
                           "\\b, \\A, \\Z, \\x.. and \\u.. are outside the subset)")

    def char_class(self, start: int) -> Callable[[str], bool]:
        negate = self.peek() == "^"
        self.pos += negate
        tests: list[Callable[[str], bool]] = []
        first = True
        while True:
            c = self.peek()
            if c is None:
                raise PatternError(f"'[' at character {start + 1} is never closed")
            if c == "]" and not first:
                self.pos += 1
                break
            first = False
            self.pos += 1
            if c == "\\":
                tests.append(self.escape(self.pos - 1))
                continue
            if c == "[":
                raise PatternError(f"'[' inside a class (character {self.pos}); escape it as '\\['")
            if self.peek() == "-" and self.pos + 1 < len(self.text) and self.text[self.pos + 1] != "]":
                high = self.text[self.pos + 1]
                if high == "\\" or high < c:
                    raise PatternError(f"range {c}-{high} at character {self.pos} is not a range of characters")
                self.pos += 2
                tests.append(lambda x, lo=c, hi=high: lo <= x <= hi)
            else:
                tests.append(_literal(c))
        return (lambda x: not any(t(x) for t in tests)) if negate else (lambda x: any(t(x) for t in tests))

    def quantified(self, node):
        c = self.peek()
        if c is None or c not in "*+?{":
            return node
        start = self.pos
        self.pos += 1
        low, high = {"*": (0, None), "+": (1, None), "?": (0, 1)}.get(c, (None, None))
        if c == "{":
            low, high = self.braces(start)
        if self.peek() == "?":  # lazy: the same full matches
            self.pos += 1
        if self.peek() is not None and self.peek() in "*+?{":
            raise PatternError(f"two quantifiers in a row at character {self.pos + 1}")
        return ("repeat", node, low, high)

    def braces(self, start: int) -> tuple[int, int | None]:
        end = self.text.find("}", self.pos)
        body = self.text[self.pos:end] if end >= 0 else ""
        low, comma, high = body.partition(",")
        if end < 0 or not low.isdigit() or (high and not high.isdigit()):
            raise PatternError(f"'{{' at character {start + 1}: write {{m}}, {{m,}} or {{m,n}}")
        self.pos = end + 1
        m = int(low)
        n = (None if comma else m) if not high else int(high)
        if m > MAX_REPEAT or (n is not None and (n > MAX_REPEAT or n < m)):
            raise PatternError(f"{{{body}}} at character {start + 1}: counts from 0 to {MAX_REPEAT}, m <= n")
        return m, n


def _literal(c: str) -> Callable[[str], bool]:
    return lambda x: x == c


# ----------------------------------------------------------------------------- program
def _emit(node, program: list[tuple]) -> None:
    if len(program) > MAX_PROGRAM:
        raise PatternError(f"more than {MAX_PROGRAM} steps once {{m,n}} are written out; use fewer repeats")
    kind = node[0]
    if kind == "char":
        program.append(node)
    elif kind == "cat":
        for item in node[1]:
            _emit(item, program)
    elif kind == "alt":
        jumps = []
        for branch in node[1][:-1]:
            split = len(program)
            program.append(None)
            _emit(branch, program)
            jumps.append(len(program))
            program.append(None)
            program[split] = ("split", split + 1, len(program))
        _emit(node[1][-1], program)
        for j in jumps:
            program[j] = ("jump", len(program))
    else:
        _, inner, low, high = node
        for _ in range(low):
            _emit(inner, program)
        if high is None:  # inner*: split to the body or past it, the body jumps back
            split = len(program)
            program.append(None)
            _emit(inner, program)
            program.append(("jump", split))
            program[split] = ("split", split + 1, len(program))
        else:
            for _ in range(high - low):  # optional copies: each may be skipped
                split = len(program)
                program.append(None)
                _emit(inner, program)
                program[split] = ("split", split + 1, len(program))
