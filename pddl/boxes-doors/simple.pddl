; The simple problem of Fig. 5.3 / Table 5.1, rebuilt from the thesis' text: the robot holds B1,
; B2 must reach L4, and the door to L4 is closed. The text says the problem has exactly one
; optimal plan, of 11 steps: put B1 down at L1, open the door, and carry B2 to L4.
;
; Where the text leaves a choice (Fig. 5.3 is a drawing): the layout. It names only L1 and L4.
; With the thesis' actions (Section 5.1.3, domain.pddl), no layout of four locations has a
; unique 11-step optimal plan that begins by putting B1 down at L1. That was checked over every
; connected layout of four locations, every door edge, every start of the robot and every
; place of B2. The smallest layouts that have one use five locations. This one is the plainest
; of them: the robot stands at L1, beside the door to L4, and B2 is at the far end (L5) of the
; corridor L1 - L2 - L3 - L5. Walking there and back is 6 moves; with B1 put down, the door
; opened, B2 picked up, carried through and put down, the plan is 11 steps. B1 can go nowhere
; else without extra steps. Stacking it on B2 (what the thesis' GBF with FF did) costs extra
; steps to take it off again.
(define (problem boxes-doors-simple)
  (:domain boxes-doors)
  (:objects l1 l2 l3 l4 l5 - location
            b1 b2 - box
            d1 - door)
  (:init (robot-at l1) (holding b1)
         (connected l1 l2) (connected l2 l1) (connected l2 l3) (connected l3 l2)
         (connected l3 l5) (connected l5 l3)
         (door-between d1 l1 l4) (door-between d1 l4 l1) (closed d1)
         (box-at b2 l5) (on-ground b2) (clear b2)
         (no-boxes l1) (no-boxes l2) (no-boxes l3) (no-boxes l4))
  (:goal (box-at b2 l4)))
