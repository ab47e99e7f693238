; The tower c-b-a upside down, stated only through `above`.
(define (problem blocks-derived-p01)
  (:domain blocks-derived)
  (:objects a b c - block)
  (:init (ontable a) (on b a) (on c b) (handempty))
  (:goal (and (above a c) (above b c))))
