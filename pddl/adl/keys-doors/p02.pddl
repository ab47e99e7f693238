; A disjunctive goal: reach r2, or stand in r1 holding k2 (shorter: 5 steps).
(define (problem keys-doors-p02)
  (:domain keys-doors)
  (:objects r0 r1 r2 - room d01 d12 - door k1 k2 - key)
  (:init (robot-at r0) (joins d01 r0 r1) (joins d12 r1 r2)
         (fits k1 d01) (fits k2 d12) (key-at k1 r0) (key-at k2 r1) (alarm r1))
  (:goal (or (robot-at r2)
             (and (robot-at r1) (exists (?k - key) (and (holding ?k) (fits ?k d12)))))))
