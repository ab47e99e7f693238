; A second task on the thesis' table (executor/bindings/basket-packing.json): every fruit into
; the basket, in any order. The basket is still a stack (only the top fruit comes out), but no
; fruit is ever out of place, so a fruit that appears late is simply put on top: the plans
; never take anything out, where fruit-stacking must unpack the apples for a late banana.
(define (domain basket-packing)
  (:requirements :strips :typing)
  (:types apple banana - fruit
          fruit basket - object)
  (:predicates
    (on-table ?f - fruit)
    (in-basket ?f - fruit ?b - basket)
    (empty ?b - basket)
    (top ?f - fruit ?b - basket)
    (on ?f - fruit ?g - fruit)
    (bottom ?f - fruit ?b - basket)
    (packed ?f - fruit))

  ; The first fruit into the empty basket.
  (:action pack-first
    :parameters (?f - fruit ?b - basket)
    :precondition (and (on-table ?f) (empty ?b))
    :effect (and (not (on-table ?f)) (not (empty ?b))
                 (in-basket ?f ?b) (top ?f ?b) (bottom ?f ?b) (packed ?f)))

  ; Any fruit on top of any other.
  (:action pack-on
    :parameters (?f - fruit ?g - fruit ?b - basket)
    :precondition (and (on-table ?f) (top ?g ?b))
    :effect (and (not (on-table ?f)) (not (top ?g ?b))
                 (in-basket ?f ?b) (top ?f ?b) (on ?f ?g) (packed ?f)))

  ; Taking the top fruit out (never needed for the goal; there for a person who wants it).
  (:action unpack
    :parameters (?f - fruit ?g - fruit ?b - basket)
    :precondition (and (top ?f ?b) (on ?f ?g))
    :effect (and (not (top ?f ?b)) (not (on ?f ?g)) (not (in-basket ?f ?b)) (not (packed ?f))
                 (top ?g ?b) (on-table ?f)))

  (:action unpack-last
    :parameters (?f - fruit ?b - basket)
    :precondition (and (top ?f ?b) (bottom ?f ?b))
    :effect (and (not (top ?f ?b)) (not (bottom ?f ?b)) (not (in-basket ?f ?b)) (not (packed ?f))
                 (empty ?b) (on-table ?f))))
