; Briefcase world (Pednault's ADL example, as in the UCPOP and IPC-era ADL collections):
; moving the briefcase moves everything in it, a conditional effect under a forall.
(define (domain briefcase)
  (:requirements :adl :typing)
  (:types location portable)
  (:predicates (at ?p - portable ?l - location)
               (in ?p - portable)
               (briefcase-at ?l - location))
  (:action move
    :parameters (?from ?to - location)
    :precondition (and (briefcase-at ?from) (not (= ?from ?to)))
    :effect (and (briefcase-at ?to) (not (briefcase-at ?from))
                 (forall (?p - portable)
                   (when (in ?p) (and (at ?p ?to) (not (at ?p ?from)))))))
  (:action put-in
    :parameters (?p - portable ?l - location)
    :precondition (and (not (in ?p)) (at ?p ?l) (briefcase-at ?l))
    :effect (in ?p))
  (:action take-out
    :parameters (?p - portable)
    :precondition (in ?p)
    :effect (not (in ?p))))
