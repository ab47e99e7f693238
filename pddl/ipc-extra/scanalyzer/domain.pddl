; Scanalyzer 3D (IPC 2008, sequential tracks): cars on conveyor segments are rotated between
; belts (2- and 4-cycles) and analysed on one belt pair. The 4-cycle actions have eight
; parameters; the static CYCLE-* relations (upper case as in the IPC file) keep grounding
; small. Analysing costs 3, rotating 1.
(define (domain scanalyzer3d)
  (:requirements :typing :action-costs)
  (:types segment car - object)
  (:predicates
    (on ?c - car ?s - segment)
    (analyzed ?c - car)
    (CYCLE-2 ?s1 ?s2 - segment)
    (CYCLE-4 ?s1 ?s2 ?s3 ?s4 - segment)
    (CYCLE-2-WITH-ANALYSIS ?s1 ?s2 - segment)
    (CYCLE-4-WITH-ANALYSIS ?s1 ?s2 ?s3 ?s4 - segment))
  (:functions (total-cost) - number)

  (:action analyze-2
    :parameters (?s1 ?s2 - segment ?c1 ?c2 - car)
    :precondition (and (CYCLE-2-WITH-ANALYSIS ?s1 ?s2) (on ?c1 ?s1) (on ?c2 ?s2))
    :effect (and (not (on ?c1 ?s1)) (not (on ?c2 ?s2)) (on ?c1 ?s2) (on ?c2 ?s1)
                 (analyzed ?c1) (increase (total-cost) 3)))

  (:action analyze-4
    :parameters (?s1 ?s2 ?s3 ?s4 - segment ?c1 ?c2 ?c3 ?c4 - car)
    :precondition (and (CYCLE-4-WITH-ANALYSIS ?s1 ?s2 ?s3 ?s4)
                       (on ?c1 ?s1) (on ?c2 ?s2) (on ?c3 ?s3) (on ?c4 ?s4))
    :effect (and (not (on ?c1 ?s1)) (not (on ?c2 ?s2)) (not (on ?c3 ?s3)) (not (on ?c4 ?s4))
                 (on ?c1 ?s4) (on ?c2 ?s1) (on ?c3 ?s2) (on ?c4 ?s3)
                 (analyzed ?c1) (increase (total-cost) 3)))

  (:action rotate-2
    :parameters (?s1 ?s2 - segment ?c1 ?c2 - car)
    :precondition (and (CYCLE-2 ?s1 ?s2) (on ?c1 ?s1) (on ?c2 ?s2))
    :effect (and (not (on ?c1 ?s1)) (not (on ?c2 ?s2)) (on ?c1 ?s2) (on ?c2 ?s1)
                 (increase (total-cost) 1)))

  (:action rotate-4
    :parameters (?s1 ?s2 ?s3 ?s4 - segment ?c1 ?c2 ?c3 ?c4 - car)
    :precondition (and (CYCLE-4 ?s1 ?s2 ?s3 ?s4)
                       (on ?c1 ?s1) (on ?c2 ?s2) (on ?c3 ?s3) (on ?c4 ?s4))
    :effect (and (not (on ?c1 ?s1)) (not (on ?c2 ?s2)) (not (on ?c3 ?s3)) (not (on ?c4 ?s4))
                 (on ?c1 ?s4) (on ?c2 ?s1) (on ?c3 ?s2) (on ?c4 ?s3)
                 (increase (total-cost) 1))))
