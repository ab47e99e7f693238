; Peg Solitaire (IPC 2008, sequential tracks). A move of one peg may chain several jumps:
; begin-move costs 1, continue-move and end-move cost 0. (move-ended) is a zero-arity
; predicate; IN-LINE is written in upper case as in the IPC file.
(define (domain pegsolitaire-sequential)
  (:requirements :typing :action-costs)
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
                       (occupied ?over) (free ?to))
    :effect (and (not (move-ended)) (not (occupied ?from)) (not (occupied ?over))
                 (not (free ?to)) (free ?from) (free ?over) (occupied ?to)
                 (last-visited ?to) (increase (total-cost) 1)))

  ; The same peg jumps again: free of charge.
  (:action jump-continue-move
    :parameters (?from - location ?over - location ?to - location)
    :precondition (and (last-visited ?from) (IN-LINE ?from ?over ?to) (occupied ?from)
                       (occupied ?over) (free ?to))
    :effect (and (not (occupied ?from)) (not (occupied ?over)) (not (free ?to))
                 (free ?from) (free ?over) (occupied ?to)
                 (not (last-visited ?from)) (last-visited ?to)
                 (increase (total-cost) 0)))

  (:action end-move
    :parameters (?loc - location)
    :precondition (last-visited ?loc)
    :effect (and (move-ended) (not (last-visited ?loc)))))
