; Four blocks: d above a, while b is on the table with nothing above it.
(define (problem blocks-derived-p02)
  (:domain blocks-derived)
  (:objects a b c d - block)
  (:init (ontable a) (on b a) (on c b) (ontable d) (handempty))
  (:goal (and (above d a) (clear b) (ontable b) (not (above c a)))))
