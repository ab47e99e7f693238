; Two documents from home to the office, a book from the office home; the briefcase ends home.
(define (problem briefcase-p01)
  (:domain briefcase)
  (:objects home office - location
            paper contract book - portable)
  (:init (briefcase-at home)
         (at paper home) (at contract home) (at book office))
  (:goal (and (at paper office) (at contract office) (at book home)
              (briefcase-at home)
              (forall (?p - portable) (not (in ?p))))))
