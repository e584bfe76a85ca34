"""Rules tight.* (integrator chains): the sup of |U^(j)| over the clamp box, by a bisection tree
whose leaves claim enclosures of U^(j) (docs/tight-bounds.md). Every leaf is re-enclosed with
this checker's own method (leaf_enclosure.py), in exact rational arithmetic."""
from fractions import Fraction as Q

from form import fail, rational, rational_list, integer
import exact as X
import rules_chain
from chain_loop import ChainLoop
from leaf_enclosure import confirm_leaf, CAP


# How a leaf's box is bisected when its enclosure does not fit: "widest" side (the default) or
# largest "smear" (check_recursion.py --split).
SPLIT = ["widest"]


def _parse_sigma(v, what):
    return rules_chain.parse_pieces(v, what, unbounded=None)


def check_spec(ctx, fact):
    d = fact.data
    if d["system"] != "integrator_chain":
        fail(f"system {d['system']!r} is not integrator_chain")
    n, p = d["n"], d["p"]
    if not 1 <= n <= 8 or not 0 <= p <= 16:
        fail("1 <= n <= 8 and 0 <= p <= 16 are required")
    if len(d["R"]) != p or any(r <= 0 for r in d["R"]):
        fail("R must have p entries (orders 1..p), all > 0")
    if len(d["sigma"]) != n:
        fail("sigma must hold n saturations")
    pieces = [_parse_sigma(s, f"sigma[{i}]") for i, s in enumerate(d["sigma"])]
    sig = {i + 1: rules_chain.membership(pc, p) for i, pc in enumerate(pieces)}
    if d["lambda"] < 1:
        fail("lambda must be >= 1")
    if d["R0"] <= 0:
        fail("R0 must be > 0")
    mu = d["mu_max"]
    if len(mu) != n - 1 or any(m <= 0 for m in mu):
        fail("mu_max must have n - 1 entries, all > 0")
    if n >= 2 and not mu[n - 2] < Q(1, 2):
        fail("mu_{n-1}^max < 1/2 fails")
    for i in range(1, n - 1):
        Lmu_next = mu[i] * sig[i + 1]["L"] * sig[i + 1]["alpha"] / sig[i + 1]["sigma_max"]
        if not mu[i - 1] < Lmu_next / 2:
            fail(f"mu_{i}^max < L_mu_{i + 1} / 2 fails")
    k, a = rules_chain.theorem1_gains(n, d["lambda"], d["R0"], mu, sig)
    if d["k"] != k:
        fail("k is not Theorem 1's gains at the spec's lambda, R0, mu_max and saturations")
    if d["a"] != a:
        fail("a is not Theorem 1's a_i at the spec's lambda, R0, mu_max and saturations")
    d["pieces"] = pieces
    d["tuples"] = sig
    ctx.spec = d
    ctx.loop = ChainLoop(n, p, k, a, pieces)


def _spec(ctx, fact):
    return ctx.cited(fact, "tight.spec", "tight.spec").data


def vector(d, name, k):
    """d[name], which must have k entries."""
    if len(d[name]) != k:
        fail(f"{name} must have {k} entries")
    return d[name]


def check_domain(ctx, fact):
    d = fact.data
    spec = _spec(ctx, fact)
    n = spec["n"]
    if d["reduction"] != "chain.clamp":
        fail(f"reduction {d['reduction']!r} is not chain.clamp")
    S, dlo, dhi = (vector(d, f, n) for f in ("S", "domain_lo", "domain_hi"))
    lo, hi = vector(d, "lo", n), vector(d, "hi", n)
    for i in range(n):
        if S[i] < spec["pieces"][i][-1][0]:
            fail(f"S_{i + 1} = {S[i]} is below the start of sigma_{i + 1}'s last piece")
        if not (dlo[i] <= -S[i] and S[i] <= dhi[i]):
            fail(f"the domain does not contain [-S_{i + 1}, S_{i + 1}]")
        if not (dlo[i] <= lo[i] < hi[i] <= dhi[i]):
            fail(f"coordinate {i}: domain_lo <= lo < hi <= domain_hi fails")
    if not ctx.loop.strictly_upper():
        fail("K A K^-1 is not strictly upper triangular (the clamp's premise)")
    check_slab(d, lo, hi, dlo, dhi)
    ctx.domain = d


def check_slab(d, lo, hi, dlo, dhi):
    """A domain fact's box [lo, hi]: the whole domain, or the slab its shard names (chain and
    skew domains alike)."""
    if "shard" not in d:
        if lo != dlo or hi != dhi:
            fail("[lo, hi] is not the whole domain, and no shard is named")
    else:
        sh = d["shard"]
        if set(sh) != {"k", "n"}:
            fail("shard is not {k, n}")
        K, N = integer(sh["k"], "shard k"), integer(sh["n"], "shard n")
        if not (N >= 2 and 1 <= K <= N):
            fail("a shard is slab K of N with 1 <= K <= N, N >= 2")
        if lo[1:] != dlo[1:] or hi[1:] != dhi[1:]:
            fail("a slab is the whole domain in every coordinate but the first")
        if (lo[0] == dlo[0]) != (K == 1) or (hi[0] == dhi[0]) != (K == N):
            fail("only slab 1 starts at the domain's lower end, only slab N ends at its upper end")


def check_leaf(ctx, fact):
    d = fact.data
    spec = _spec(ctx, fact)
    n = spec["n"]
    if not 0 <= d["order"] <= spec["p"]:
        fail("order is not in 0..p")
    lo, hi = vector(d, "lo", n), vector(d, "hi", n)
    if any(a > b for a, b in zip(lo, hi)):
        fail("lo > hi in some coordinate")
    result = confirm_leaf(ctx.loop, d["order"], list(zip(lo, hi)), d["enclosure"],
                          split=SPLIT[0])
    if result[0] == "refuted":
        _, point, value = result
        fail(f"U^({d['order']}) = {value} ~ {float(value):.10g} at the point "
             f"[{', '.join(str(x) for x in point)}] of the box lies outside the claimed "
             f"enclosure")
    ctx.leaf_pieces[fact.id] = result[1]
    if result[0] == "undecided":
        ctx.undecided.append(fact.id)


def check_witness(ctx, fact):
    d = fact.data
    spec = _spec(ctx, fact)
    n = spec["n"]
    if not 0 <= d["order"] <= spec["p"]:
        fail("order is not in 0..p")
    w, x = vector(d, "w", n), vector(d, "x", n)
    if ctx.loop.state_of(w) != x:
        fail("x is not the state whose saturation arguments are w")
    v = ctx.loop.U(w, d["order"])
    if d["value"] != v:
        fail(f"value = {d['value']} where U^({d['order']}) at the state is {v}")


def _replay(tree, lo, hi):
    """The leaf boxes of the preorder tree from [lo, hi], and whether the root's lower child is a
    mirror leaf "M" (on a root split at 0)."""
    boxes = []
    pos = 0
    mirror = False

    def node(box, depth, is_root_lower):
        nonlocal pos, mirror
        if pos >= len(tree):
            fail("the tree ends before its last node")
        t = tree[pos]
        pos += 1
        if t == "L":
            boxes.append(box)
            return
        if t == "M":
            if not is_root_lower:
                fail('a mirror leaf "M" is only allowed as the root\'s lower child')
            mirror = True
            return
        if not isinstance(t, list) or len(t) != 2:
            fail(f"tree node {pos - 1} is not \"L\", \"M\" or [coordinate, point]")
        dim = integer(t[0], "split coordinate")
        if not 0 <= dim < len(box[0]):
            fail(f"tree node {pos - 1} splits coordinate {dim}, out of range")
        a = rational(t[1], "split point")
        blo, bhi = box
        if not blo[dim] < a < bhi[dim]:
            fail(f"tree node {pos - 1} splits at {a}, not strictly inside the box")
        if depth == 0 and tree[pos:pos + 1] == ["M"] and a != 0:
            fail('a mirror leaf "M" needs the root split at 0')
        below = (blo, bhi[:dim] + [a] + bhi[dim + 1:])
        above = (blo[:dim] + [a] + blo[dim + 1:], bhi)
        node(below, depth + 1, depth == 0)
        node(above, depth + 1, False)

    if not isinstance(tree, list) or not tree:
        fail("the tree is not a nonempty list")
    node((list(lo), list(hi)), 0, False)
    if pos != len(tree):
        fail("the tree has nodes after its last leaf")
    return boxes, mirror


def check_bound(ctx, fact):
    d = fact.data
    spec = ctx.spec
    dom = ctx.cited(fact, "tight.domain", "tight.domain").data
    order = d["order"]
    if not 1 <= order <= spec["p"]:
        fail("order is not in 1..p")
    boxes, mirror = _replay(d["tree"], dom["lo"], dom["hi"])
    # A mirror leaf stands for the image of the upper half under w -> -w: U^(j) is odd when every
    # sigma is (the format gives each sigma's pieces on r >= 0 of an odd function, and
    # tight.spec checked sigma(0) = 0: its first piece is alpha r).
    if mirror and any(a != -b for a, b in zip(dom["lo"], dom["hi"])):
        fail("a mirror leaf needs a domain symmetric about 0 (lo = -hi)")
    upper = leaves_upper(ctx, fact, "tight.leaf", order, boxes)
    wit = [the_witness(ctx, fact, "tight.witness", order)]
    # The witness bounds the max over this log's box from below only if it lies in it.
    if not all(a <= w <= b for a, w, b in zip(dom["lo"], wit[0].data["w"], dom["hi"])):
        fail("the witness lies outside the log's box")
    verdict(d, upper, abs(wit[0].data["value"]), spec["R"][order - 1], order)


def leaves_upper(ctx, fact, leaf_rule, order, boxes):
    """The cited leaves of `leaf_rule` (each cited once counts once) must be the tree's leaf
    boxes in preorder, all of this order; returns the max of their |enclosure|, which the
    bound's `upper` must equal."""
    leaves = []
    seen = set()
    for c in fact.cites:
        f = ctx.facts.get(c)
        if f is not None and f.rule == leaf_rule and c not in seen:
            seen.add(c)
            leaves.append(f)
    if len(leaves) != len(boxes):
        fail(f"the tree has {len(boxes)} leaves, the fact cites {len(leaves)} {leaf_rule} facts")
    for k, (f, (blo, bhi)) in enumerate(zip(leaves, boxes)):
        if f.data["order"] != order:
            fail(f"the cited leaf {f.id} is of order {f.data['order']}")
        if f.data["lo"] != blo or f.data["hi"] != bhi:
            fail(f"the cited leaf {f.id} is not the tree's leaf {k} (in preorder)")
    upper = max(max(abs(f.data["enclosure"][0]), abs(f.data["enclosure"][1])) for f in leaves) \
        if leaves else Q(0)
    if fact.data["upper"] != upper:
        fail(f"upper = {fact.data['upper']} where the max of the leaves' |enclosure| is {upper}")
    return upper


def the_witness(ctx, fact, witness_rule, order):
    """The one cited witness of `witness_rule` of this order."""
    wit = []
    for c in set(fact.cites):
        f = ctx.facts.get(c)
        if f is not None and f.rule == witness_rule and f.data["order"] == order:
            wit.append(f)
    if len(wit) != 1:
        fail(f"the fact cites {len(wit)} {witness_rule} facts of order {order}, not one")
    return wit[0]


def verdict(d, upper, lower, R, order):
    """A bound's lower (the witness's), R and status against the checked upper."""
    if d["lower"] != lower:
        fail(f"lower = {d['lower']} where the witness's is {lower}")
    if lower > upper:
        fail("lower > upper")
    if d["R"] != R:
        fail(f"R = {d['R']} where R_{order} = {R}")
    status = "CERTIFIED" if upper <= R else ("VIOLATED" if lower > R else "UNDECIDED")
    if d["status"] != status:
        fail(f"status {d['status']} where it is {status}")


def end_of_log(ctx):
    bounds = ctx.by_rule("tight.bound")
    for j in range(1, ctx.spec["p"] + 1):
        if sum(1 for b in bounds if b.data["order"] == j) != 1:
            fail(f"not exactly one tight.bound of order {j}")


CHECKS = {"tight.spec": check_spec, "tight.domain": check_domain, "tight.leaf": check_leaf,
          "tight.witness": check_witness, "tight.bound": check_bound}
