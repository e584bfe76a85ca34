"""The combination of tight shards (docs/proof-format.md, "The order of a log"; docs/tight-bounds.md,
"Shards"; skew logs "combine the same way"): when several logs are given and one of them names a shard, each is checked alone and
then together they must be of one family (LTI logs: after the same lti.spec and lti.reduction),
have the same spec and domain, name shards 1..N each once, have slabs that tile the domain, and
bound the same orders against the same R_j. The combined bound of an order is the largest upper
bound and the largest lower bound of the shards, the lower not above the upper.

As the document says: the domain is compared by its box (domain_lo, domain_hi; the reduction
too, which the family fixes), not by S or the informational doc; a spec or an LTI fact by its
data as written (cites aside); the cut points need not be the t_k of `pbound certify --shard`,
only consecutive; the combined status is CERTIFIED if upper <= R_j, VIOLATED if lower > R_j,
else UNDECIDED; a log that names no shard given with shards makes them not combine."""
import json

from form import dec, fmt_q
from table import RULES


class DoNotCombine(Exception):
    """Exit 1: the shards do not combine."""


def canonical(fact):
    """The fact as compared between shards: its rule and its data, equal as JSON values (field
    by field as written: one more trailing zero in a polynomial makes two facts differ)."""
    return json.dumps([fact.rule, fact.raw], sort_keys=True)


def _prefix(ctx):
    """The LTI facts a shard's problem follows, canonical (empty for a chain log)."""
    if not ctx.lti:
        return []
    return [canonical(ctx.order[0]), canonical(ctx.order[1])]


def _problem(ctx):
    return next(f for f in ctx.order if f.rule in ("tight.spec", "tight.skew.spec"))


def _bound_rule(ctx):
    return "tight.skew.bound" if ctx.family == "tight.skew" else "tight.bound"


def _shard(ctx):
    sh = getattr(ctx, "domain", None)
    sh = None if sh is None else sh.get("shard")
    return None if sh is None else (sh["k"], sh["n"])


def names_a_shard(ctx):
    return ctx.family in ("tight", "tight.skew") and getattr(ctx, "domain", None) is not None \
        and _shard(ctx) is not None


def combine(logs):
    """logs: [(path, ctx)] of logs each checked alone (every fact holds). Returns, per order in
    increasing order, (order, lower, upper, R, status); raises DoNotCombine."""
    first = logs[0][1]
    for _, ctx in logs:
        if ctx.family not in ("tight", "tight.skew") or ctx.family != first.family \
                or ctx.lti != first.lti:
            raise DoNotCombine("the logs are of different kinds of system (one family: tight "
                               "chain logs or tight skew logs, all LTI or none)")
    for _, ctx in logs:
        if _prefix(ctx) != _prefix(first):
            raise DoNotCombine("the logs reduce different LTI systems (lti.spec, lti.reduction)")
    for _, ctx in logs:
        if canonical(_problem(ctx)) != canonical(_problem(first)):
            raise DoNotCombine(f"the logs certify different closed loops ({_problem(first).rule})")
    box = ("reduction", "domain_lo", "domain_hi")
    for _, ctx in logs:
        if getattr(ctx, "domain", None) is None or getattr(first, "domain", None) is None:
            raise DoNotCombine("a log has no domain fact (tight.domain or tight.skew.domain)")
        if any(ctx.domain[k] != first.domain[k] for k in box):
            raise DoNotCombine("the logs have different domains (tight.domain or "
                               "tight.skew.domain: reduction, domain_lo, domain_hi)")
    ns = {(_shard(ctx) or (1, 1))[1] for _, ctx in logs}  # a whole-domain log: 1 slab of 1
    if len(ns) != 1:
        raise DoNotCombine("the logs split the domain into different numbers of shards "
                           "(a log of the whole domain names none)")
    n = ns.pop()
    by_k = {}
    for path, ctx in logs:
        k = _shard(ctx)[0]
        if k in by_k:
            raise DoNotCombine(f"shard {k} of {n} is given twice ({by_k[k][0]} and {path})")
        by_k[k] = (path, ctx)
    if len(by_k) != n:
        missing = [k for k in range(1, n + 1) if k not in by_k]
        raise DoNotCombine(f"{len(by_k)} of {n} shards given (missing: "
                           f"{', '.join(str(k) for k in missing)})")
    dlo, dhi = first.domain["domain_lo"], first.domain["domain_hi"]
    edge = dlo[0]
    for k in range(1, n + 1):
        d = by_k[k][1].domain
        if d["lo"][0] != edge:
            raise DoNotCombine(f"shard {k} starts at {fmt_q(d['lo'][0])} along the first "
                               f"coordinate, where the previous ends (or the domain starts) "
                               f"at {fmt_q(edge)}: the slabs do not tile the domain")
        if d["lo"][1:] != dlo[1:] or d["hi"][1:] != dhi[1:]:
            raise DoNotCombine(f"shard {k}'s slab is not the whole domain in every coordinate "
                               f"but the first")
        edge = d["hi"][0]
    if edge != dhi[0]:
        raise DoNotCombine(f"the last shard ends at {fmt_q(edge)}, not at the domain's end "
                           f"{fmt_q(dhi[0])}")
    bounds = {}
    for k in range(1, n + 1):
        ctx = by_k[k][1]
        mine = {b.data["order"]: b.data for b in ctx.by_rule(_bound_rule(ctx))}
        if k == 1:
            orders = sorted(mine)
        elif sorted(mine) != orders:
            raise DoNotCombine(f"shard {k} bounds the orders {sorted(mine)}, shard 1 {orders}")
        for j, b in mine.items():
            bounds.setdefault(j, []).append(b)
    out = []
    for j in orders:
        bs = bounds[j]
        if any(b["R"] != bs[0]["R"] for b in bs):
            raise DoNotCombine(f"the shards bound order {j} against different R_{j}")
        upper = max(b["upper"] for b in bs)
        lower = max(b["lower"] for b in bs)
        R = bs[0]["R"]
        if lower > upper:
            raise DoNotCombine(f"order {j}: the combined lower bound {fmt_q(lower)} is above the "
                               f"combined upper bound {fmt_q(upper)}")
        status = "CERTIFIED" if upper <= R else ("VIOLATED" if lower > R else "UNDECIDED")
        out.append((j, lower, upper, R, status))
    return out


def combined_lines(result):
    """The combined bounds as `pbound check` prints them, each followed by its exact ends."""
    lines = []
    for j, lower, upper, R, status in result:
        lines.append(f"combined: order {j}: {status}, {dec(lower, 'down')} <= sup |U^({j})| <= "
                     f"{dec(upper, 'up')}")
        lines.append(f"combined exactly: order {j}: lower {fmt_q(lower)}, upper {fmt_q(upper)}, "
                     f"R {fmt_q(R)}")
    return lines
