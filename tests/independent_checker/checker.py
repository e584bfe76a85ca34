"""The driver: the order of a log, the form of each fact, the rules, the end-of-log claims."""
from form import (NotAProofLog, FactFails, fail, read_lines, check_header, check_fact_shape,
                  parse_data, render)
from table import RULES, UNSUPPORTED
import rules_chain
import rules_skew
import rules_lti
import rules_tight
import rules_tight_skew

PROBLEM_RULES = {"chain.spec", "skew.spec", "tight.spec", "tight.skew.spec"}
CHECKS = {}
CHECKS.update(rules_chain.CHECKS)
CHECKS.update(rules_skew.CHECKS)
CHECKS.update(rules_lti.CHECKS)
CHECKS.update(rules_tight.CHECKS)
CHECKS.update(rules_tight_skew.CHECKS)


def family_of(rule):
    """The family a rule belongs to: chain, skew, tight (chains) or tight.skew."""
    return "tight.skew" if rule.startswith("tight.skew.") else rule.split(".")[0]


TIGHT = ("tight", "tight.skew")


class Unsupported(Exception):
    """The log uses a rule this checker does not implement."""


class Fact:
    def __init__(self, index, fid, rule, cites, data, raw):
        self.index, self.id, self.rule, self.cites, self.data, self.raw = \
            index, fid, rule, cites, data, raw


class Context:
    """What the checked facts so far establish."""

    def __init__(self):
        self.facts = {}
        self.order = []
        self.family = None       # "chain", "skew", "tight" or "tight.skew"
        self.lti = False
        self.spec = None         # the parsed problem spec
        self.reduction = None    # the parsed lti.reduction
        self.leaf_pieces = {}    # tight leaf id -> pieces its confirmation took
        self.undecided = []      # tight leaf ids not confirmed within the cap

    def cited(self, fact, fid, rules):
        if fid not in fact.cites:
            fail(f"does not cite {fid}")
        other = self.facts.get(fid)
        if other is None:
            fail(f"cites {fid}, which is not an earlier fact")
        if isinstance(rules, str):
            rules = (rules,)
        if other.rule not in rules:
            fail(f"cites {fid}, a {other.rule} fact, where the rule needs {' or '.join(rules)}")
        return other

    def by_rule(self, rule):
        return [f for f in self.order if f.rule == rule]


def _check_position(ctx, fact):
    k = len(ctx.order)  # facts before this one
    rule = fact.rule
    if k == 0:
        if rule == "lti.spec":
            ctx.lti = True
        elif rule not in PROBLEM_RULES:
            fail("the first fact of a log states the problem (chain.spec, skew.spec, tight.spec, "
                 "tight.skew.spec or lti.spec)")
    elif ctx.lti and k == 1:
        if rule != "lti.reduction":
            fail("the second fact of an LTI log is its lti.reduction")
    elif ctx.lti and k == 2:
        if rule not in PROBLEM_RULES:
            fail("the third fact of an LTI log states the reduced problem")
    else:
        if rule in PROBLEM_RULES or rule in ("lti.spec", "lti.reduction"):
            fail("a log states one problem (and one LTI system)")
    fam = family_of(rule)
    if fam in ("chain", "skew", "tight", "tight.skew") and ctx.family is not None and fam != ctx.family:
        fail(f"a {fam} fact in a {ctx.family} log")


def read_log(path):
    """The log's lines (number, JSON value) once it is read as a proof log: header, facts of
    the five keys. Raises NotAProofLog (exit 2) otherwise."""
    lines = read_lines(path)
    if not lines:
        raise NotAProofLog("the file is empty: no header")
    if len(lines) == 1:
        raise NotAProofLog("it holds no fact")
    check_header(lines[0][1])
    for number, value in lines[1:]:
        check_fact_shape(value, number)
    return lines


def check_log(path, stats=None, lines=None):
    """Returns (exit_code, failing_fact_id_or_None, message). A dict given as stats receives
    the pieces each tight leaf took ("leaf_pieces": {leaf id: pieces}) and the context of the
    checked facts ("context", for the combination of shards). lines: the log as read_log gave
    it (read from path otherwise)."""
    if lines is None:
        try:
            lines = read_log(path)
        except NotAProofLog as e:
            return 2, None, str(e)
    for _, value in lines[1:]:
        if value["rule"] in UNSUPPORTED:
            raise Unsupported(f"rule {value['rule']} (tight bounds) is out of this checker's scope")
    ctx = Context()
    if stats is not None:
        stats["leaf_pieces"] = ctx.leaf_pieces
        stats["context"] = ctx
    seen = set()
    for index, (number, value) in enumerate(lines[1:], start=1):
        fid, rule = value["id"], value["rule"]
        try:
            if fid in seen:
                fail(f"the id {fid} is used twice")
            seen.add(fid)
            if rule not in RULES:
                fail(f"unknown rule {rule}")
            fields, template = RULES[rule]
            for c in value["cites"]:
                if c not in ctx.facts:
                    fail(f"cites {c}, which is not an earlier fact")
            data = parse_data(value["data"], fields)
            if render(template, value["data"]) != value.get("statement"):
                fail(f"statement differs from its rendering {render(template, value['data'])!r}")
            fact = Fact(index, fid, rule, value["cites"], data, value["data"])
            _check_position(ctx, fact)
            CHECKS[rule](ctx, fact)
            if rule in PROBLEM_RULES:
                ctx.family = family_of(rule)
            ctx.facts[fid] = fact
            ctx.order.append(fact)
        except FactFails as e:
            return 1, fid, f"fact {index} ({fid}, rule {rule}): {e}"
    try:
        end_of_log(ctx)
    except FactFails as e:
        return 1, "(end of log)", f"end of log: {e}"
    if ctx.family in TIGHT:
        pieces = list(ctx.leaf_pieces.values())
        summary = (f"{len(ctx.leaf_pieces)} leaves, pieces per leaf: max {max(pieces, default=0)}, "
                   f"total {sum(pieces)}")
        if ctx.undecided:
            return 4, ctx.undecided[0], (f"UNDECIDED: {len(ctx.undecided)} leaves not confirmed "
                                         f"within {rules_tight.CAP} pieces each (first "
                                         f"{ctx.undecided[0]}); every other fact re-derived; "
                                         f"{summary}")
        return 0, None, f"OK: {len(ctx.order)} facts re-derived; {summary}"
    return 0, None, f"OK: {len(ctx.order)} facts re-derived"


def end_of_log(ctx):
    if ctx.family is None:
        fail("the log states no problem")
    if ctx.family == "chain":
        rules_chain.end_of_log(ctx)
    elif ctx.family == "tight":
        rules_tight.end_of_log(ctx)
    elif ctx.family == "tight.skew":
        rules_tight_skew.end_of_log(ctx)
    else:
        rules_skew.end_of_log(ctx)
    if ctx.lti:
        rules_lti.end_of_log(ctx)
