; Fields watered through valves from a spring, in the style of the IPC 2004 PSR and optical
; telegraph domains' flow predicates: whether a field is watered is derived (the closure of
; open valves from a source field), and waiting grows every watered field, a conditional
; effect whose condition is a derived fact. Valves toggle by conditional effects. Written for
; Lookahead's tests of PDDL 2.2 axioms.
(define (domain irrigation)
  (:requirements :adl :derived-predicates)
  (:types field valve)
  (:predicates (open ?v - valve) (pipe ?v - valve ?from - field ?to - field)
               (source ?f - field) (grown ?f - field) (watered ?f - field))

  (:action toggle
    :parameters (?v - valve)
    :effect (and (when (open ?v) (not (open ?v)))
                 (when (not (open ?v)) (open ?v))))

  (:action wait
    :parameters ()
    :effect (forall (?f - field) (when (and (watered ?f) (not (source ?f))) (grown ?f))))

  (:derived (watered ?f - field)
    (or (source ?f)
        (exists (?v - valve ?g - field) (and (open ?v) (pipe ?v ?g ?f) (watered ?g))))))
