; Power flow in a network of lines joined by switches, after the IPC 2004 power supply
; restoration domain (PSR): whether a line is fed is derived, as the transitive closure of
; closed switches from a source; the network is dangerous when a faulty line is fed, and a
; line is safely fed when it is fed and the network is not dangerous (negation across
; strata). Switches may only be closed in a network that is not dangerous. Written for
; Lookahead's tests of PDDL 2.2 axioms.
(define (domain power-flow)
  (:requirements :adl :derived-predicates)
  (:types line switch)
  (:predicates (closed ?s - switch) (joins ?s - switch ?a - line ?b - line)
               (source ?l - line) (faulty ?l - line)
               (fed ?l - line) (dangerous) (safely-fed ?l - line))

  (:action close
    :parameters (?s - switch)
    :precondition (and (not (closed ?s)) (not (dangerous)))
    :effect (closed ?s))

  (:action open
    :parameters (?s - switch)
    :precondition (closed ?s)
    :effect (not (closed ?s)))

  (:derived (fed ?l - line)
    (or (source ?l)
        (exists (?s - switch ?m - line)
          (and (closed ?s) (or (joins ?s ?m ?l) (joins ?s ?l ?m)) (fed ?m)))))

  (:derived (dangerous)
    (exists (?l - line) (and (faulty ?l) (fed ?l))))

  (:derived (safely-fed ?l - line)
    (and (fed ?l) (not (dangerous)))))
