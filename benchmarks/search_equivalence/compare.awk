# awk -f compare.awk OLD NEW: compares the runs of OLD with the same runs of NEW like diff, but allows the evaluation counts to drop where the
# search now keeps each state's h and preferred operators (evaluator.hpp): eager greedy search
# with FF's preferred operators evaluates each expanded state once, not twice (old evaluated
# = new evaluated + expanded), and enforced hill-climbing evaluates a state met in several
# plateau searches once (new <= old). Enforced hill-climbing's plan is now traced in the search
# space, which cuts out the loops its walk made (a plateau search that came back to a state
# already on the plan), so its cost and length may drop too. Every other field must be equal.
BEGIN { FS = "\t"; bad = 0 }
NR == FNR { old[$1 FS $2] = $0; next }
{
  key = $1 FS $2
  if (!(key in old)) { ++unchecked; next }  # not in a partial baseline
  split(old[key], o, FS)
  same = 1
  ehc = ($2 ~ /^ehc-/)
  for (i = 3; i <= NF; ++i) if (i != 6 && !(ehc && i >= 9) && $i != o[i]) same = 0
  if ($2 == "gbf-ff") ok = (o[6] == $6 + $4)
  else if (ehc) ok = ($6 <= o[6] && $9 <= o[9] && $10 <= o[10] && ($10 == 0) == (o[10] == 0))
  else ok = ($6 == o[6])
  if (!same || !ok) { print "< " old[key]; print "> " $0; bad = 1 }
  ++n; delete old[key]
}
END {
  for (k in old) { print "missing: " old[k]; bad = 1 }
  if (bad) exit 1
  print "equivalent: " n " runs" (unchecked ? ", " unchecked " runs not in the baseline" : "")
}
