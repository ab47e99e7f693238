; Two routes to f2: through f1 (whose valve v1 is open) and through f3. f2 must grow and f1
; must not, so v1 is shut first and the water goes round by f3.
(define (problem irrigation-p02)
  (:domain irrigation)
  (:objects spring f1 f2 f3 - field v1 v2 v3 v4 - valve)
  (:init (source spring) (pipe v1 spring f1) (pipe v2 f1 f2) (pipe v3 spring f3)
         (pipe v4 f3 f2) (open v1) (open v2))
  (:goal (and (grown f2) (not (grown f1)))))
