; Peg Solitaire (IPC 2008) with negative preconditions: the same domain as domain.pddl,
; except that a jump asks (not (occupied ?to)) instead of (free ?to). The effects keep (free)
; up to date, so the problems of this folder are the same tasks for both domain files.
(define (domain pegsolitaire-sequential)
  (:requirements :typing :negative-preconditions :action-costs)
  (:types location - object)
  (:predicates
    (IN-LINE ?x ?y ?z - location)
    (occupied ?l - location)
    (free ?l - location)
    (move-ended)
    (last-visited ?l - location))
  (:functions (total-cost) - number)

  ; Jump the peg on ?from over ?over onto ?to: the start of a move.
  (:action jump-new-move
    :parameters (?from - location ?over - location ?to - location)
    :precondition (and (move-ended) (IN-LINE ?from ?over ?to) (occupied ?from)
                       (occupied ?over) (not (occupied ?to)))
    :effect (and (not (move-ended)) (not (occupied ?from)) (not (occupied ?over))
                 (not (free ?to)) (free ?from) (free ?over) (occupied ?to)
                 (last-visited ?to) (increase (total-cost) 1)))

  ; The same peg jumps again: free of charge.
  (:action jump-continue-move
    :parameters (?from - location ?over - location ?to - location)
    :precondition (and (last-visited ?from) (IN-LINE ?from ?over ?to) (occupied ?from)
                       (occupied ?over) (not (occupied ?to)))
    :effect (and (not (occupied ?from)) (not (occupied ?over)) (not (free ?to))
                 (free ?from) (free ?over) (occupied ?to)
                 (not (last-visited ?from)) (last-visited ?to)
                 (increase (total-cost) 0)))

  (:action end-move
    :parameters (?loc - location)
    :precondition (last-visited ?loc)
    :effect (and (move-ended) (not (last-visited ?loc)))))
