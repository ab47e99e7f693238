; parking p02, written by pddl/ipc-extra/generate.py
(define (problem parking-p02)
  (:domain parking)
  (:objects
    car_00 car_01 car_02 car_03 car_04 car_05 - car
    curb_0 curb_1 curb_2 curb_3 - curb
  )
  (:init
    (at-curb car_02)
    (at-curb-num car_02 curb_2)
    (at-curb car_03)
    (at-curb-num car_03 curb_1)
    (at-curb car_01)
    (at-curb-num car_01 curb_0)
    (at-curb car_04)
    (at-curb-num car_04 curb_3)
    (behind-car car_05 car_02)
    (behind-car car_00 car_01)
    (car-clear car_00)
    (car-clear car_03)
    (car-clear car_04)
    (car-clear car_05)
    (= (total-cost) 0)
  )
  (:goal (and
    (at-curb-num car_00 curb_2)
    (at-curb-num car_01 curb_0)
    (at-curb-num car_03 curb_3)
    (at-curb-num car_02 curb_1)
    (behind-car car_04 car_00)
    (behind-car car_05 car_03)
  ))
  (:metric minimize (total-cost))
)
