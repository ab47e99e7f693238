; Three locations: each portable goes one location further round a triangle.
(define (problem briefcase-p02)
  (:domain briefcase)
  (:objects home office bank - location
            paper key cheque - portable)
  (:init (briefcase-at home)
         (at paper home) (at key office) (at cheque bank))
  (:goal (and (at paper office) (at key bank) (at cheque home)
              (forall (?p - portable) (not (in ?p))))))
