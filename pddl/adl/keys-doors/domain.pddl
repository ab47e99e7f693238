; A robot in a corridor of rooms joined by doors; a door opens for whoever holds a key that
; fits it. Existential, universal, disjunctive and implied preconditions, equality.
(define (domain keys-doors)
  (:requirements :adl :typing)
  (:types room door key)
  (:predicates (robot-at ?r - room)
               (joins ?d - door ?r1 - room ?r2 - room)
               (open ?d - door)
               (fits ?k - key ?d - door)
               (key-at ?k - key ?r - room)
               (holding ?k - key)
               (alarm ?r - room))
  (:action move
    :parameters (?from ?to - room)
    :precondition (and (robot-at ?from) (not (= ?from ?to))
                       (exists (?d - door)
                         (and (open ?d) (or (joins ?d ?from ?to) (joins ?d ?to ?from)))))
    :effect (and (robot-at ?to) (not (robot-at ?from))))
  (:action unlock
    :parameters (?d - door ?r - room)
    :precondition (and (robot-at ?r) (not (open ?d))
                       (exists (?other - room) (or (joins ?d ?r ?other) (joins ?d ?other ?r)))
                       (exists (?k - key) (and (holding ?k) (fits ?k ?d))))
    :effect (open ?d))
  (:action pick
    :parameters (?k - key ?r - room)
    :precondition (and (robot-at ?r) (key-at ?k ?r)
                       (forall (?h - key) (imply (holding ?h) (= ?h ?k))))
    :effect (and (holding ?k) (not (key-at ?k ?r))))
  (:action drop
    :parameters (?k - key ?r - room)
    :precondition (and (robot-at ?r) (holding ?k) (not (alarm ?r)))
    :effect (and (key-at ?k ?r) (not (holding ?k)))))
