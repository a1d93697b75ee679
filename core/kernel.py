"""Straight-line float kernels traced from the component-form formulas.

The solver writes its per-frame geometry once, as functions of component tuples and an ops set
``m`` (``core.quat``: ``SCALAR`` evaluates them on floats, ``ARRAY`` on arrays). :func:`trace`
evaluates such a function once more, on symbols, with ``m = TRACE``: every arithmetic step is
recorded, and the record is compiled into one plain Python function of floats. That function does
the same float operations in the same order as the ``SCALAR`` evaluation, minus the interpreter's
overhead between them (calls, tuple packing, attribute loads) and minus the steps that a known
constant makes trivial (``x·0``, ``x·1``, ``x+0``: exact for finite values, and the solver only
ever sees finite inputs). Constants such as a rest frame's entries are passed as plain floats and
folded in; they become literals of the generated code.

Used by the solver's live path, where one frame costs a few thousand float operations and the
overhead between them is a third of the time. ``Kernel.source`` shows the generated code.

The same record also compiles for arrays (``Kernel.array``, the batch path): one ufunc call per
step, each writing into a buffer the kernel keeps, so a pass allocates nothing and the folded steps
cost nothing there either. ``Kernel.array_source`` shows that code.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from core import quat

_NS = {"sqrt": math.sqrt, "atan2": math.atan2, "sin": math.sin, "cos": math.cos, "copysign": math.copysign}


class _Tape:
    """The record: one line per step, ``(outputs, template, args)``; ``{0}``, ``{1}``… in the
    template stand for the args, ``{o0}``, ``{o1}``… for the outputs (blocks of several lines)."""

    def __init__(self) -> None:
        self.lines: list[tuple[tuple[str, ...], str, tuple]] = []
        self.memo: dict[tuple, Sym] = {}
        self.negated: dict[str, Sym] = {}     # a negation's name → what it negates
        self.count = 0

    def fresh(self) -> str:
        self.count += 1
        return f"v{self.count}"

    def op(self, fmt: str, args: tuple, boolean: bool = False) -> Sym:
        key = (fmt,) + tuple(a.name if isinstance(a, Sym) else (type(a).__name__, repr(a)) for a in args)
        hit = self.memo.get(key)
        if hit is not None:
            return hit
        name = self.fresh()
        self.lines.append(((name,), _indexed(fmt), args))
        s = self.memo[key] = Sym(self, name, boolean)
        return s


def _indexed(fmt: str) -> str:
    """``{}`` placeholders numbered, so uses can be counted in the template."""
    if "{}" not in fmt:
        return fmt
    parts = fmt.split("{}")
    return "".join(p + ("{%d}" % i if i < len(parts) - 1 else "") for i, p in enumerate(parts))


def _lit(a) -> str:
    if isinstance(a, Sym):
        return a.name
    if isinstance(a, bool):
        return repr(a)
    a = float(a)
    if math.isinf(a):
        return "INF" if a > 0 else "(-INF)"
    return repr(a) if a >= 0 or math.copysign(1.0, a) > 0 else f"({a!r})"


def _const(a) -> bool:
    return not isinstance(a, Sym)


class Sym:
    """A traced value: the name of a local of the generated function."""

    __slots__ = ("boolean", "name", "tape")

    def __init__(self, tape: _Tape, name: str, boolean: bool = False):
        self.tape, self.name, self.boolean = tape, name, boolean

    # Folding keeps the float semantics of the untraced evaluation for finite operands (a
    # negation is exact, so ``a + (−b)`` is ``a − b`` to the last bit).
    def _negated(self):
        return self.tape.negated.get(self.name)

    def _sum(self, o, minus: bool):
        """``self + o`` (``self − o`` with ``minus``), zeros and negations folded."""
        if self.boolean and isinstance(o, Sym) and o.boolean:
            raise TypeError("adding two traced truth values means 'or' on arrays: convert one with * 1.0")
        if _const(o):
            if o == 0.0 and not self.boolean:
                return self
        else:
            n = o._negated()
            if n is not None:
                return self._sum(n, not minus)
        n = self._negated()
        if n is not None and not minus:
            return o - n            # (−x) + o
        return self.tape.op("{} - {}" if minus else "{} + {}", (self, o))

    def __add__(self, o):
        return self._sum(o, False)

    def __radd__(self, o):
        if o == 0.0 and not self.boolean:
            return self
        n = self._negated()
        if n is not None:
            return o - n
        return self.tape.op("{} + {}", (o, self))

    def __sub__(self, o):
        return self._sum(o, True)

    def __rsub__(self, o):
        if o == 0.0 and not self.boolean:
            return -self
        n = self._negated()
        if n is not None:
            return o + n
        return self.tape.op("{} - {}", (o, self))

    def __mul__(self, o):
        if _const(o):
            if o == 0.0:
                return 0.0
            if o == 1.0 and not self.boolean:
                return self
            if o == -1.0 and not self.boolean:
                return -self
            n = self._negated()
            if n is not None:
                return n * -o
        return self.tape.op("{} * {}", (self, o))

    def __rmul__(self, o):
        return self.__mul__(o)   # float products commute exactly

    def __truediv__(self, o):
        if _const(o) and o == 1.0 and not self.boolean:
            return self
        return self.tape.op("{} / {}", (self, o))

    def __rtruediv__(self, o):
        return self.tape.op("{} / {}", (o, self))

    def __neg__(self):
        n = self._negated()
        if n is not None:
            return n
        out = self.tape.op("-{}", (self,))
        self.tape.negated[out.name] = self
        return out

    def __lt__(self, o):
        return self.tape.op("{} < {}", (self, o), True)

    def __gt__(self, o):
        return self.tape.op("{} > {}", (self, o), True)

    def __le__(self, o):
        return self.tape.op("{} <= {}", (self, o), True)

    def __ge__(self, o):
        return self.tape.op("{} >= {}", (self, o), True)

    def __and__(self, o):
        return self.tape.op("{} and {}", (self, o), True)

    __rand__ = __and__

    def __or__(self, o):
        return self.tape.op("{} or {}", (self, o), True)

    __ror__ = __or__

    def __bool__(self):
        raise TypeError("a traced value has no truth value: use m.where")

    __hash__ = None  # type: ignore[assignment]


def _tape_of(*args) -> _Tape | None:
    for a in args:
        if isinstance(a, Sym):
            return a.tape
    return None


def _call(fn: str, *args):
    tape = _tape_of(*args)
    if tape is None:
        return _NS[fn](*args)
    return tape.op(fn + "(" + ", ".join("{}" for _ in args) + ")", args)


def _maximum(a, b):
    tape = _tape_of(a, b)
    if tape is None:
        return max(a, b)
    return tape.op("{0} if {0} >= {1} else {1}", (a, b))


def _minimum(a, b):
    tape = _tape_of(a, b)
    if tape is None:
        return min(a, b)
    return tape.op("{0} if {0} <= {1} else {1}", (a, b))


_WHERE = "{1} if {0} else {2}"


def _where(c, a, b):
    if _const(c):
        return a if c else b
    return c.tape.op(_WHERE, (c, a, b))


def _from_matrix(m00, m01, m02, m10, m11, m12, m20, m21, m22):
    """``quat.SCALAR.from_matrix`` as an if/else block (the same branches and formulas)."""
    args = (m00, m01, m02, m10, m11, m12, m20, m21, m22)
    tape = _tape_of(*args)
    if tape is None:
        return quat.SCALAR.from_matrix(*args)
    out = tuple(tape.fresh() for _ in range(5))       # x, y, z, w and a temporary
    code = "\n".join((
        "{o3} = 0.5 * sqrt(max(1.0 + {0} + {4} + {8}, 0.0))",
        "if {o3} > 0.5:",
        "    {o4} = 0.25 / {o3}",
        "    {o0} = ({7} - {5}) * {o4}",
        "    {o1} = ({2} - {6}) * {o4}",
        "    {o2} = ({3} - {1}) * {o4}",
        "else:",
        "    {o0} = 0.5 * copysign(sqrt(max(1.0 + {0} - {4} - {8}, 0.0)), {7} - {5})",
        "    {o1} = 0.5 * copysign(sqrt(max(1.0 - {0} + {4} - {8}, 0.0)), {2} - {6})",
        "    {o2} = 0.5 * copysign(sqrt(max(1.0 - {0} - {4} + {8}, 0.0)), {3} - {1})"))
    tape.lines.append((out, code, args))
    return tuple(Sym(tape, n) for n in out[:4])


class _TraceOps:
    sqrt = staticmethod(lambda x: _call("sqrt", x))
    atan2 = staticmethod(lambda y, x: _call("atan2", y, x))
    sin = staticmethod(lambda x: _call("sin", x))
    cos = staticmethod(lambda x: _call("cos", x))
    copysign = staticmethod(lambda x, y: _call("copysign", x, y))
    maximum = staticmethod(_maximum)
    minimum = staticmethod(_minimum)
    where = staticmethod(_where)
    from_matrix = staticmethod(_from_matrix)


#: The ops set that records instead of computing (see ``core.quat.SCALAR``).
TRACE = _TraceOps()


_ARRAY_CACHE: dict[str, tuple] = {}


class Kernel:
    """A compiled trace: call it with the same structure of arguments as the traced function's
    symbolic ones (nested tuples/lists of floats); it returns the same structure of floats (lists
    where the traced function returned lists, tuples where it returned tuples).

    ``Kernel.array`` runs the same trace on arrays (the batch path): any float argument may be an
    array, all of one shape, and every step writes into a buffer of that shape kept by the kernel
    (``ufunc(..., out=)``: no allocation per step, and the buffers stay in cache). Comparisons give
    boolean masks, ``where`` selects, and a result the trace folded to a constant stays a float.
    It computes what the ``ARRAY`` evaluation of the formula computes, minus the folded steps and
    the repeated subexpressions. Its results live in those buffers: they hold until the kernel
    next runs on arrays of that shape, so copy what must outlive that.
    """

    def __init__(self, fn: Callable, source: str, name: str, make_array: Callable):
        self.fn, self.source, self.__name__ = fn, source, name
        self._make_array = make_array      # compiled on first use: the live path never needs it
        self._array_fn: Callable | None = None
        self._work: dict[tuple, list] = {}

    def __call__(self, *args):
        return self.fn(*args)

    @property
    def array_source(self) -> str:
        self._compile_array()
        return self._array_source

    def _compile_array(self) -> None:
        if self._array_fn is None:
            # The scalar source spells out the whole trace (constants included): kernels traced
            # alike, e.g. by each Solver of one avatar, share one compiled array form.
            made = _ARRAY_CACHE.get(self.source)
            if made is None:
                if len(_ARRAY_CACHE) >= 512:
                    _ARRAY_CACHE.clear()
                made = _ARRAY_CACHE[self.source] = self._make_array()
            self._array_fn, self._array_source, self._registers = made
            self._make_array = None

    def array(self, *args):
        self._compile_array()
        shapes: list[tuple] = []
        _shapes(args, shapes)
        shape = np.broadcast_shapes(*shapes)
        work = self._work.get(shape)
        if work is None:
            if len(self._work) >= 4:         # a few chunk sizes at most; drop the old ones
                self._work.clear()
            nf, nb = self._registers
            work = self._work[shape] = [np.empty(shape) for _ in range(nf)] + [np.empty(shape, bool) for _ in range(nb)]
        return self._array_fn(work, *args)


def _shapes(value, acc: list) -> None:
    if isinstance(value, np.ndarray):
        acc.append(value.shape)
    elif isinstance(value, (tuple, list)):
        for v in value:
            _shapes(v, acc)


def _symbols(tape: _Tape, shape, prefix: str) -> Any:
    """Symbols in the nested structure ``shape``: None a single value, an int n a sequence of n
    values, a tuple one entry per item."""
    if shape is None:
        return Sym(tape, prefix)
    if isinstance(shape, int):
        return tuple(Sym(tape, f"{prefix}_{i}") for i in range(shape))
    return tuple(_symbols(tape, s, f"{prefix}_{i}") for i, s in enumerate(shape))


def _unpack(shape, prefix: str, path: str, need: set[str], out: list[str]) -> None:
    """Lines that bind the needed symbols of an argument, indexing into it (so a sequence may be
    longer than its shape, and parts never read cost nothing)."""
    if shape is None:
        if prefix != path and prefix in need:
            out.append(f"    {prefix} = {path}")
        return
    if isinstance(shape, int):
        names = [f"{prefix}_{i}" for i in range(shape)]
        if any(n in need for n in names):
            out.append(f"    {', '.join(names)}{',' if shape == 1 else ''} = {path}")
        return
    for i, s in enumerate(shape):
        _unpack(s, f"{prefix}_{i}", f"{path}[{i}]", need, out)


_MAX_DEPTH = 24   # nesting of inlined subexpressions (the parser has limits; readability too)


def _emit(lines: list, result) -> tuple[list[str], str]:
    """Code for the kept ``lines`` and the ``result`` expression.

    A step whose value is read once is written into its reader (no local of its own); the other
    values get locals, reused once dead, so a kernel keeps a small frame."""
    uses: dict[str, int] = {}

    def count(value) -> None:
        if isinstance(value, (tuple, list)):
            for v in value:
                count(v)
        elif isinstance(value, Sym):
            uses[value.name] = uses.get(value.name, 0) + 1

    for outs, fmt, args in lines:
        for i, x in enumerate(args):
            if isinstance(x, Sym):
                uses[x.name] = uses.get(x.name, 0) + fmt.count("{%d}" % i)
    count(result)
    text: dict[str, tuple[str, int, frozenset]] = {}      # inlined name → (expression, depth, reads)
    planned = []                                          # (outs, fmt, rendered args, reads)

    def arg(x):
        if isinstance(x, Sym):
            if x.name in text:
                e, d, r = text[x.name]
                return e, d, r
            return "{%s}" % x.name, 0, frozenset((x.name,))
        return _lit(x), 0, frozenset()

    for outs, fmt, args in lines:
        parts = [arg(x) for x in args]
        depth = 1 + max((d for _, d, _ in parts), default=0)
        reads = frozenset().union(*(r for _, _, r in parts)) if parts else frozenset()
        if len(outs) == 1 and "{o" not in fmt and uses.get(outs[0], 0) == 1 and depth <= _MAX_DEPTH:
            text[outs[0]] = ("(" + fmt.format(*(e for e, _, _ in parts)) + ")", depth, reads)
            continue
        planned.append((outs, fmt, [e for e, _, _ in parts], reads))
    final = _render(result, text)
    # Liveness over the planned lines, then locals from a pool.
    last: dict[str, int] = {}
    for i, (_, _, _, reads) in enumerate(planned):
        for r in reads:
            last[r] = i
    result_reads = set()
    _reads(result, text, result_reads)
    for r in result_reads:
        last[r] = len(planned)
    where: dict[str, str] = {}
    free: list[str] = []
    n_locals = 0
    out_lines: list[str] = []
    for i, (outs, fmt, parts, reads) in enumerate(planned):
        names = {}
        for j, o in enumerate(outs):
            if free:
                where[o] = free.pop()
            else:
                n_locals += 1
                where[o] = f"t{n_locals}"
            names[f"o{j}"] = where[o]
        body = fmt.format(*parts, **names) if "{o" in fmt else f"{where[outs[0]]} = " + fmt.format(*parts)
        out_lines.append(_bind(body, where))
        for r in reads:         # freed after the outputs are placed: a block reads after it writes
            if last.get(r) == i and r in where:
                free.append(where.pop(r))
        for o in outs:
            if o not in last and o in where:     # a block's temporary
                free.append(where.pop(o))
    return out_lines, _bind(final, where)


def _bind(code: str, where: dict[str, str]) -> str:
    """Replace ``{name}`` placeholders by the local holding it (inputs keep their own names)."""
    out, i = [], 0
    while True:
        j = code.find("{", i)
        if j < 0:
            out.append(code[i:])
            return "".join(out)
        k = code.index("}", j)
        out.append(code[i:j])
        name = code[j + 1:k]
        out.append(where.get(name, name))
        i = k + 1


def _reads(value, text, acc: set) -> None:
    if isinstance(value, (tuple, list)):
        for v in value:
            _reads(v, text, acc)
    elif isinstance(value, Sym):
        if value.name in text:
            acc.update(text[value.name][2])
        else:
            acc.add(value.name)


def _render(value, text, boolean=lambda e: f"float({e})") -> str:
    if isinstance(value, list):
        return "[" + ", ".join(_render(v, text, boolean) for v in value) + "]"
    if isinstance(value, tuple):
        inner = ", ".join(_render(v, text, boolean) for v in value)
        return f"({inner},)" if len(value) == 1 else f"({inner})"
    if isinstance(value, Sym):
        e = text[value.name][0] if value.name in text else "{%s}" % value.name
        return boolean(e) if value.boolean else e
    return _lit(value)


def _names(value, acc: set[str]) -> set[str]:
    if isinstance(value, (tuple, list)):
        for v in value:
            _names(v, acc)
    elif isinstance(value, Sym):
        acc.add(value.name)
    return acc


# -- the array flavour -------------------------------------------------------------------------

_UFUNCS = {"{0} + {1}": "add", "{0} - {1}": "subtract", "{0} * {1}": "multiply", "{0} / {1}": "divide",
           "-{0}": "negative", "{0} < {1}": "less", "{0} > {1}": "greater", "{0} <= {1}": "less_equal",
           "{0} >= {1}": "greater_equal", "{0} and {1}": "logical_and", "{0} or {1}": "logical_or",
           "sqrt({0})": "sqrt", "atan2({0}, {1})": "arctan2", "sin({0})": "sin", "cos({0})": "cos",
           "copysign({0}, {1})": "copysign", "{0} if {0} >= {1} else {1}": "maximum",
           "{0} if {0} <= {1} else {1}": "minimum"}
_BOOLEAN = {"less", "greater", "less_equal", "greater_equal", "logical_and", "logical_or"}
_ARRAY_NS = {name: getattr(np, name) for name in _UFUNCS.values()}
_ARRAY_NS["copyto"] = np.copyto


def _at(v, i):
    return v[i] if isinstance(v, np.ndarray) else v


def _from_matrix_into(x, y, z, w, k, big, m00, m01, m02, m10, m11, m12, m20, m21, m22):
    """``quat.ARRAY.from_matrix`` into the buffers x, y, z, w (k, big: scratch), the same numbers:
    the branch for turns beyond 120° is computed on the samples that take it only."""
    np.add(1.0, m00, out=w)
    w += m11
    w += m22
    np.maximum(w, 0.0, out=w)
    np.sqrt(w, out=w)
    w *= 0.5
    np.maximum(w, 0.5, out=k)
    np.divide(0.25, k, out=k)
    np.subtract(m21, m12, out=x)
    x *= k
    np.subtract(m02, m20, out=y)
    y *= k
    np.subtract(m10, m01, out=z)
    z *= k
    np.greater(w, 0.5, out=big)
    if not big.all():
        i = np.flatnonzero(~big)
        x[i], y[i], z[i], _ = quat.ARRAY.from_matrix(*(_at(v, i) for v in (m00, m01, m02, m10, m11, m12, m20, m21, m22)))


_ARRAY_NS["from_matrix_into"] = _from_matrix_into


def _emit_array(lines: list, result) -> tuple[list[str], str, tuple[int, int]]:
    """The kept ``lines`` as one ufunc call per step, each writing into a register: a buffer
    from the kernel's workspace, float (``t…``) or boolean (``k…``), reused once its value is
    dead. Returns the code, the result expression and how many registers of each kind."""
    last: dict[str, int] = {}
    for i, (_, _, args) in enumerate(lines):
        for x in args:
            if isinstance(x, Sym):
                last[x.name] = i
    for name in _names(result, set()):
        last[name] = len(lines)
    where: dict[str, str] = {}
    free: dict[str, list[str]] = {"t": [], "k": []}
    count = {"t": 0, "k": 0}

    def register(kind: str) -> str:
        if free[kind]:
            return free[kind].pop()
        count[kind] += 1
        return f"{kind}{count[kind]}"

    def arg(x) -> str:
        return where.get(x.name, x.name) if isinstance(x, Sym) else _lit(x)

    code: list[str] = []
    for i, (outs, fmt, args) in enumerate(lines):
        a = [arg(x) for x in args]
        if len(outs) > 1:               # the from_matrix block: x, y, z, w and a temporary
            regs = [register("t") for _ in range(5)] + [register("k")]
            code.append(f"from_matrix_into({', '.join(regs)}, {', '.join(a)})")
            for o, r in zip(outs[:4], regs):
                where[o] = r
            free["t"].append(regs[4])
            free["k"].append(regs[5])
        elif fmt == _WHERE:
            r = where[outs[0]] = register("t")
            code.append(f"copyto({r}, {a[2]})")
            code.append(f"copyto({r}, {a[1]}, where={a[0]})")
        else:
            ufunc = _UFUNCS[fmt]
            r = where[outs[0]] = register("k" if ufunc in _BOOLEAN else "t")
            # out positionally where numpy allows it: a cheaper call
            out = f"out={r}" if ufunc in ("maximum", "minimum") else r
            code.append(f"{ufunc}({', '.join(a)}, {out})")
        for x in {x.name for x in args if isinstance(x, Sym)}:    # freed after the outputs are placed
            if last.get(x) == i and x in where:
                r = where.pop(x)
                free[r[0]].append(r)
        for o in outs[:4]:
            if o not in last and o in where:
                r = where.pop(o)
                free[r[0]].append(r)
    final = _bind(_render(result, {}, boolean=lambda e: e), where)
    return code, final, (count["t"], count["k"])


def trace(fn: Callable, shapes: tuple, name: str = "kernel") -> Kernel:
    """Compile ``fn(*args)`` for arguments of the given ``shapes`` (see :func:`_symbols`) into a
    :class:`Kernel`. ``fn`` computes with ``TRACE`` as its ops set and takes no decisions on its
    arguments' values other than through ``m.where``/``m.maximum``/``m.minimum``."""
    tape = _Tape()
    args = [_symbols(tape, s, f"a{i}") for i, s in enumerate(shapes)]
    result = fn(*args)
    need = _names(result, set())      # keep only the steps the result needs
    keep = []
    for line in reversed(tape.lines):
        if any(o in need for o in line[0]):
            keep.append(line)
            need.update(x.name for x in line[2] if isinstance(x, Sym))
    keep.reverse()
    head = [f"def {name}(" + ", ".join(f"a{i}" for i in range(len(shapes))) + "):"]
    for i, s in enumerate(shapes):
        _unpack(s, f"a{i}", f"a{i}", need, head)
    body, final = _emit(keep, result)
    lines = head + ["    " + ln for code in body for ln in code.split("\n")] + [f"    return {final}"]
    source = "\n".join(lines) + "\n"
    ns = dict(_NS, INF=math.inf)
    exec(compile(source, f"<kernel {name}>", "exec"), ns)

    def make_array():
        code, final, registers = _emit_array(keep, result)
        names = [f"t{i + 1}" for i in range(registers[0])] + [f"k{i + 1}" for i in range(registers[1])]
        lines = [head[0].replace("(", "(work, ", 1)]
        if names:
            lines.append(f"    {', '.join(names)}{',' if len(names) == 1 else ''} = work")
        lines += head[1:] + ["    " + ln for ln in code] + [f"    return {final}"]
        array_source = "\n".join(lines) + "\n"
        ans = dict(_ARRAY_NS, INF=math.inf)
        exec(compile(array_source, f"<kernel {name} on arrays>", "exec"), ans)
        return ans[name], array_source, registers

    return Kernel(ns[name], source, name, make_array)
