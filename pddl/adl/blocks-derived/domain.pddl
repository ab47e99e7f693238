; Blocksworld with derived predicates, after the IPC 2000 blocks domain: `clear` is not kept
; by the actions but derived (no block on it, not held), and `above` is the transitive closure
; of `on`, which goals use. Written for Lookahead's tests of PDDL 2.2 axioms.
(define (domain blocks-derived)
  (:requirements :adl :derived-predicates)
  (:types block)
  (:predicates (on ?x - block ?y - block) (ontable ?x - block) (holding ?x - block)
               (handempty) (clear ?x - block) (above ?x - block ?y - block))

  (:action pick-up
    :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (handempty)) (holding ?x)))

  (:action put-down
    :parameters (?x - block)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (ontable ?x) (handempty)))

  (:action stack
    :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (on ?x ?y) (handempty)))

  (:action unstack
    :parameters (?x - block ?y - block)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (not (on ?x ?y)) (not (handempty)) (holding ?x)))

  (:derived (clear ?x - block)
    (and (not (holding ?x)) (not (exists (?y - block) (on ?y ?x)))))

  (:derived (above ?x - block ?y - block)
    (or (on ?x ?y) (exists (?z - block) (and (on ?x ?z) (above ?z ?y))))))
