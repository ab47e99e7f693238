; A ring s - l1 - l2 - l3 - l4 - s with a faulty l2, currently fed: the network is dangerous,
; so the faulty line must be cut off before any switch may close. l1 and l3 must be safely fed.
(define (problem power-flow-p02)
  (:domain power-flow)
  (:objects s l1 l2 l3 l4 - line w1 w2 w3 w4 w5 - switch)
  (:init (source s) (faulty l2)
         (joins w1 s l1) (joins w2 l1 l2) (joins w3 l2 l3) (joins w4 l3 l4) (joins w5 l4 s)
         (closed w1) (closed w2))
  (:goal (and (safely-fed l1) (safely-fed l3))))
