; TPP (Travelling Purchaser), propositional version (IPC 2006). Quantities are level objects
; linked by (next ...). The subtypes are declared before their supertypes on purpose.
(define (domain TPP-Propositional)
  (:requirements :strips :typing)
  (:types depot market - place        ; subtypes first,
          truck goods - locatable     ; their parents below
          place locatable level - object)
  (:predicates
    (loaded ?g - goods ?t - truck ?l - level)
    (ready-to-load ?g - goods ?m - market ?l - level)
    (stored ?g - goods ?l - level)
    (on-sale ?g - goods ?m - market ?l - level)
    (next ?l1 ?l2 - level)
    (at ?t - truck ?p - place)
    (connected ?p1 ?p2 - place))

  (:action drive
    :parameters (?t - truck ?from ?to - place)
    :precondition (and (at ?t ?from) (connected ?from ?to))
    :effect (and (not (at ?t ?from)) (at ?t ?to)))

  ; Buy one unit: on-sale goes down a level, ready-to-load up a level.
  (:action buy
    :parameters (?t - truck ?g - goods ?m - market ?l1 ?l2 ?l3 ?l4 - level)
    :precondition (and (at ?t ?m) (on-sale ?g ?m ?l2) (ready-to-load ?g ?m ?l3)
                       (next ?l2 ?l1) (next ?l4 ?l3))
    :effect (and (on-sale ?g ?m ?l1) (not (on-sale ?g ?m ?l2))
                 (ready-to-load ?g ?m ?l4) (not (ready-to-load ?g ?m ?l3))))

  (:action load
    :parameters (?g - goods ?t - truck ?m - market ?l1 ?l2 ?l3 ?l4 - level)
    :precondition (and (at ?t ?m) (loaded ?g ?t ?l3) (ready-to-load ?g ?m ?l2)
                       (next ?l2 ?l1) (next ?l4 ?l3))
    :effect (and (loaded ?g ?t ?l4) (not (loaded ?g ?t ?l3))
                 (ready-to-load ?g ?m ?l1) (not (ready-to-load ?g ?m ?l2))))

  (:action unload
    :parameters (?t - truck ?g - goods ?d - depot ?l1 ?l2 ?l3 ?l4 - level)
    :precondition (and (at ?t ?d) (loaded ?g ?t ?l2) (stored ?g ?l3)
                       (next ?l2 ?l1) (next ?l4 ?l3))
    :effect (and (loaded ?g ?t ?l1) (not (loaded ?g ?t ?l2))
                 (stored ?g ?l4) (not (stored ?g ?l3)))))
