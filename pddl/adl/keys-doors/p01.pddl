; r0 -d01- r1 -d12- r2: the key of d12 lies behind d01, whose key is in r0; one key at a time
; (pick's universal precondition), so the first key must be dropped, and not in r1 (alarm).
(define (problem keys-doors-p01)
  (:domain keys-doors)
  (:objects r0 r1 r2 - room d01 d12 - door k1 k2 - key)
  (:init (robot-at r0) (joins d01 r0 r1) (joins d12 r1 r2)
         (fits k1 d01) (fits k2 d12) (key-at k1 r0) (key-at k2 r1) (alarm r1))
  (:goal (and (robot-at r2) (forall (?k - key) (not (holding ?k))))))
