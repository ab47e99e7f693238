#!/usr/bin/env python3
"""Writes the problems of pddl/ipc-extra (pNN.pddl in each domain folder).

The domains are hand-written encodings of IPC domains (see README.md); the problems are small
to medium instances built here so that each is solvable by construction (connected maps,
enough fuel or capacity, peg solitaire boards made by reverse jumps from the goal). Seeded,
so the files are reproducible.

usage: generate.py [ROOT]   (default: the folder of this script)
"""
import math
import os
import random
import sys


def fmt(name, domain, objects, init, goal, metric=False):
    lines = [f"(define (problem {name})", f"  (:domain {domain})", "  (:objects"]
    for typ, names in objects:
        lines.append("    " + " ".join(names) + (f" - {typ}" if typ else ""))
    lines.append("  )")
    lines.append("  (:init")
    for fact in init:
        lines.append(f"    {fact}")
    lines.append("  )")
    lines.append("  (:goal (and")
    for fact in goal:
        lines.append(f"    {fact}")
    lines.append("  ))")
    if metric:
        lines.append("  (:metric minimize (total-cost))")
    lines.append(")")
    return "\n".join(lines) + "\n"


def connected_graph(rng, n, extra):
    """Undirected edges: a random spanning tree plus `extra` chords."""
    edges = set()
    for i in range(1, n):
        j = rng.randrange(i)
        edges.add((j, i))
    tries = 0
    while extra > 0 and tries < 1000:
        tries += 1
        a, b = rng.sample(range(n), 2)
        e = (min(a, b), max(a, b))
        if e not in edges:
            edges.add(e)
            extra -= 1
    return sorted(edges)


# ---------------------------------------------------------------------------------------
def rovers(seed, n_rovers, n_way, n_obj, n_soil, n_rock, n_img):
    rng = random.Random(seed)
    w = [f"waypoint{i}" for i in range(n_way)]
    rov = [f"rover{i}" for i in range(n_rovers)]
    stores = [f"rover{i}store" for i in range(n_rovers)]
    cams = [f"camera{i}" for i in range(n_rovers)]
    modes = ["colour", "high_res", "low_res"]
    objs = [f"objective{i}" for i in range(n_obj)]
    edges = connected_graph(rng, n_way, n_way // 2)
    init = ["(at_lander general waypoint0)", "(channel_free general)"]
    vis = set()
    for a, b in edges:
        vis.add((a, b)); vis.add((b, a))
    for _ in range(n_way):
        a, b = rng.sample(range(n_way), 2)
        vis.add((a, b)); vis.add((b, a))
    init += [f"(visible {w[a]} {w[b]})" for a, b in sorted(vis)]
    for i, r in enumerate(rov):
        init += [f"(at {r} {w[rng.randrange(n_way)]})", f"(available {r})",
                 f"(store_of {stores[i]} {r})", f"(empty {stores[i]})",
                 f"(equipped_for_soil_analysis {r})", f"(equipped_for_rock_analysis {r})",
                 f"(equipped_for_imaging {r})",
                 f"(on_board {cams[i]} {r})", f"(calibration_target {cams[i]} {objs[i % n_obj]})"]
        init += [f"(supports {cams[i]} {m})" for m in modes if m != modes[i % 3] or i == 0]
        for a, b in edges:
            init += [f"(can_traverse {r} {w[a]} {w[b]})", f"(can_traverse {r} {w[b]} {w[a]})"]
    for o in objs:
        for k in rng.sample(range(n_way), 2):
            init.append(f"(visible_from {o} {w[k]})")
    soil = rng.sample(range(1, n_way), n_soil)
    rock = rng.sample(range(1, n_way), n_rock)
    init += [f"(at_soil_sample {w[k]})" for k in soil]
    init += [f"(at_rock_sample {w[k]})" for k in rock]
    goal = [f"(communicated_soil_data {w[k]})" for k in soil]
    goal += [f"(communicated_rock_data {w[k]})" for k in rock]
    for k in range(n_img):
        goal.append(f"(communicated_image_data {objs[k % n_obj]} {modes[k % 2]})")
    objects = [("rover", rov), ("waypoint", w), ("store", stores), ("camera", cams),
               ("mode", modes), ("lander", ["general"]), ("objective", objs)]
    return objects, init, goal


def zenotravel(seed, n_air, n_people, n_city, n_fuel=7):
    rng = random.Random(seed)
    planes = [f"plane{i}" for i in range(1, n_air + 1)]
    people = [f"person{i}" for i in range(1, n_people + 1)]
    cities = [f"city{i}" for i in range(n_city)]
    levels = [f"fl{i}" for i in range(n_fuel)]
    init = []
    for p in planes:
        init += [f"(at {p} {rng.choice(cities)})", f"(fuel-level {p} {rng.choice(levels[1:4])})"]
    goal = []
    for p in people:
        a, b = rng.sample(cities, 2)
        init.append(f"(at {p} {a})")
        goal.append(f"(at {p} {b})")
    init += [f"(next {levels[i]} {levels[i + 1]})" for i in range(n_fuel - 1)]
    goal.append(f"(at {planes[0]} {cities[0]})")
    objects = [("aircraft", planes), ("person", people), ("city", cities), ("flevel", levels)]
    return objects, init, goal


def tpp(seed, n_goods, n_markets, n_trucks, n_levels, junction=False):
    rng = random.Random(seed)
    goods = [f"goods{i}" for i in range(1, n_goods + 1)]
    markets = [f"market{i}" for i in range(1, n_markets + 1)]
    trucks = [f"truck{i}" for i in range(1, n_trucks + 1)]
    levels = [f"level{i}" for i in range(n_levels + 1)]
    places = ["depot1"] + markets
    init = [f"(next {levels[i + 1]} {levels[i]})" for i in range(n_levels)]
    for a in places:
        for b in places:
            if a != b and (a == "depot1" or b == "depot1" or rng.random() < 0.6):
                if not (junction and "depot1" in (a, b)):
                    init.append(f"(connected {a} {b})")
    if junction:  # the depot is reached only through a place that is neither depot nor market
        for p in places:
            init += [f"(connected junction1 {p})", f"(connected {p} junction1)"]
    for t in trucks:
        init.append(f"(at {t} depot1)")
    goal = []
    for g in goods:
        total = 0
        for m in markets:
            q = rng.randrange(0, n_levels + 1)
            total += q
            init += [f"(on-sale {g} {m} {levels[q]})", f"(ready-to-load {g} {m} level0)"]
        for t in trucks:
            init.append(f"(loaded {g} {t} level0)")
        init.append(f"(stored {g} level0)")
        want = max(1, min(total, n_levels))
        if total == 0:  # make sure something is on sale
            init.remove(f"(on-sale {g} {markets[0]} level0)")
            init.append(f"(on-sale {g} {markets[0]} level1)")
        goal.append(f"(stored {g} {levels[want]})")
    objects = [("market", markets), ("depot", ["depot1"]), ("truck", trucks),
               ("goods", goods), ("level", levels)]
    if junction:
        objects.append(("place", ["junction1"]))  # typed by the supertype only
    return objects, init, goal


def storage(seed, rows, cols, n_crates, n_hoists):
    rng = random.Random(seed)
    areas = [f"depot0-{r}-{c}" for r in range(1, rows + 1) for c in range(1, cols + 1)]
    conts = [f"container-0-{i}" for i in range(n_crates)]
    crates = [f"crate{i}" for i in range(n_crates)]
    hoists = [f"hoist{i}" for i in range(n_hoists)]
    init = []
    for r in range(1, rows + 1):
        for c in range(1, cols + 1):
            a = f"depot0-{r}-{c}"
            init.append(f"(in {a} depot0)")
            for dr, dc in ((0, 1), (1, 0), (0, -1), (-1, 0)):
                if 1 <= r + dr <= rows and 1 <= c + dc <= cols:
                    init.append(f"(connected {a} depot0-{r + dr}-{c + dc})")
    init += ["(connected loadarea depot0-1-1)", "(connected depot0-1-1 loadarea)"]
    for ca, cr in zip(conts, crates):
        init += [f"(in {ca} container0)", f"(on {cr} {ca})", f"(in {cr} container0)",
                 f"(connected loadarea {ca})", f"(connected {ca} loadarea)"]
    hoist_areas = rng.sample(areas, n_hoists)
    for h, a in zip(hoists, hoist_areas):
        init += [f"(at {h} {a})", f"(available {h})"]
    init += [f"(clear {a})" for a in areas if a not in hoist_areas]
    for a in crates:
        for b in crates:
            if a != b:
                init.append(f"(compatible {a} {b})")
    goal = [f"(in {c} depot0)" for c in crates]
    objects = [("storearea", areas + conts), ("hoist", hoists), ("crate", crates),
               ("container", ["container0"]), ("depot", ["depot0"]),
               ("transitarea", ["loadarea"])]
    return objects, init, goal


def grid(seed, w, h, n_goal_keys):
    """A wall of locked cells in column w//2; the keys that open them lie on the left, the
    keys of the goal on the right."""
    rng = random.Random(seed)
    cell = lambda x, y: f"node{x}-{y}"
    shapes = ["triangle", "square", "diamond"]
    wall = w // 2
    init = []
    places = [cell(x, y) for x in range(w) for y in range(h)]
    for x in range(w):
        for y in range(h):
            for dx, dy in ((1, 0), (0, 1), (-1, 0), (0, -1)):
                if 0 <= x + dx < w and 0 <= y + dy < h:
                    init.append(f"(conn {cell(x, y)} {cell(x + dx, y + dy)})")
    init += [f"(place {p})" for p in places] + [f"(shape {s})" for s in shapes]
    keys = []
    for y in range(h):
        s = shapes[y % len(shapes)]
        init += [f"(locked {cell(wall, y)})", f"(lock-shape {cell(wall, y)} {s})"]
    left = [cell(x, y) for x in range(wall) for y in range(h)]
    right = [cell(x, y) for x in range(wall + 1, w) for y in range(h)]
    for i, s in enumerate(shapes):
        k = f"key{i}"
        keys.append(k)
        init += [f"(key {k})", f"(key-shape {k} {s})", f"(at {k} {rng.choice(left)})"]
    goal = []
    for j in range(n_goal_keys):
        k = f"gkey{j}"
        keys.append(k)
        init += [f"(key {k})", f"(key-shape {k} {shapes[j % 3]})", f"(at {k} {rng.choice(right)})"]
        goal.append(f"(at {k} {rng.choice(left)})")
    init += [f"(open {p})" for p in places if not p.startswith(f"node{wall}-")]
    init += [f"(at-robot {cell(0, 0)})", "(arm-empty)"]
    goal.append(f"(at-robot {cell(w - 1, h - 1)})")
    return [(None, places + shapes + keys)], [i.upper() for i in init], [g.upper() for g in goal]


def parking(seed, n_curbs, n_cars):
    rng = random.Random(seed)
    curbs = [f"curb_{i}" for i in range(n_curbs)]
    cars = [f"car_{i:02d}" for i in range(n_cars)]

    def layout():
        order = cars[:]
        rng.shuffle(order)
        slots = [(c, 0) for c in range(n_curbs)] + [(c, 1) for c in range(n_curbs)]
        front = {}
        facts = []
        used = rng.sample(range(n_curbs), min(n_curbs, n_cars))
        # first place one car at each used curb, then the rest behind
        k = 0
        for c in used:
            if k == len(order):
                break
            front[c] = order[k]
            facts.append(("curb", order[k], curbs[c]))
            k += 1
        behind_ok = list(front.keys())
        rng.shuffle(behind_ok)
        for c in behind_ok:
            if k == len(order):
                break
            facts.append(("behind", order[k], front[c]))
            k += 1
        assert k == len(order), "too many cars"
        del slots
        return facts

    init_l, goal_l = layout(), layout()
    init = []
    occupied_curbs = {f[2] for f in init_l if f[0] == "curb"}
    has_behind = {f[2] for f in init_l if f[0] == "behind"}
    for kind, car, where in init_l:
        if kind == "curb":
            init += [f"(at-curb {car})", f"(at-curb-num {car} {where})"]
        else:
            init.append(f"(behind-car {car} {where})")
    init += [f"(car-clear {c})" for c in cars if c not in has_behind]
    init += [f"(curb-clear {c})" for c in curbs if c not in occupied_curbs]
    init.append("(= (total-cost) 0)")
    goal = [f"(at-curb-num {car} {w})" if kind == "curb" else f"(behind-car {car} {w})"
            for kind, car, w in goal_l]
    return [("car", cars), ("curb", curbs)], init, goal


def barman(seed, n_cocktails, n_goal_shots):
    rng = random.Random(seed)
    ingredients = ["ingredient1", "ingredient2", "ingredient3"]
    cocktails = [f"cocktail{i}" for i in range(1, n_cocktails + 1)]
    shots = [f"shot{i}" for i in range(1, n_goal_shots + 2)]
    dispensers = [f"dispenser{i}" for i in range(1, 4)]
    levels = ["l0", "l1", "l2"]
    init = ["(ontable shaker1)", "(clean shaker1)", "(empty shaker1)",
            "(handempty left)", "(handempty right)",
            "(shaker-empty-level shaker1 l0)", "(shaker-level shaker1 l0)",
            "(next l0 l1)", "(next l1 l2)"]
    for s in shots:
        init += [f"(ontable {s})", f"(clean {s})", f"(empty {s})"]
    for d, i in zip(dispensers, ingredients):
        init.append(f"(dispenses {d} {i})")
    for c in cocktails:
        a, b = rng.sample(ingredients, 2)
        init += [f"(cocktail-part1 {c} {a})", f"(cocktail-part2 {c} {b})"]
    init.append("(= (total-cost) 0)")
    goal = [f"(contains {shots[k]} {cocktails[k % n_cocktails]})" for k in range(n_goal_shots)]
    objects = [("shaker", ["shaker1"]), ("hand", ["left", "right"]), ("shot", shots),
               ("ingredient", ingredients), ("cocktail", cocktails),
               ("dispenser", dispensers), ("level", levels)]
    return objects, init, goal


def floortile(rows, cols, robot_starts):
    """Rows 0..rows; rows 1..rows are painted in a chequer pattern, row 0 stays clear."""
    t = lambda r, c: f"tile_{r}-{c}"
    tiles = [t(r, c) for r in range(rows + 1) for c in range(1, cols + 1)]
    robots = [f"robot{i}" for i in range(1, len(robot_starts) + 1)]
    init = []
    starts = set()
    for i, (robot, (r, c)) in enumerate(zip(robots, robot_starts)):
        init += [f"(robot-at {robot} {t(r, c)})", f"(robot-has {robot} {'white' if i % 2 == 0 else 'black'})"]
        starts.add(t(r, c))
    init += [f"(clear {x})" for x in tiles if x not in starts]
    init += ["(available-color white)", "(available-color black)"]
    for r in range(rows + 1):
        for c in range(1, cols + 1):
            if r < rows:
                init.append(f"(up {t(r + 1, c)} {t(r, c)})")
                init.append(f"(down {t(r, c)} {t(r + 1, c)})")
            if c < cols:
                init.append(f"(right {t(r, c + 1)} {t(r, c)})")
                init.append(f"(left {t(r, c)} {t(r, c + 1)})")
    init.append("(= (total-cost) 0)")
    goal = [f"(painted {t(r, c)} {'white' if (r + c) % 2 == 0 else 'black'})"
            for r in range(1, rows + 1) for c in range(1, cols + 1)]
    objects = [("robot", robots), ("tile", tiles), ("color", ["white", "black"])]
    return objects, init, goal


def transport(seed, n_loc, n_trucks, n_packages, capacity):
    rng = random.Random(seed)
    locs = [f"city-loc-{i}" for i in range(1, n_loc + 1)]
    pos = [(rng.randrange(100), rng.randrange(100)) for _ in locs]
    edges = connected_graph(rng, n_loc, n_loc // 2)
    init = []
    for a, b in edges:
        d = max(1, math.ceil(math.dist(pos[a], pos[b]) / 4))
        for x, y in ((a, b), (b, a)):
            init += [f"(road {locs[x]} {locs[y]})", f"(= (road-length {locs[x]} {locs[y]}) {d})"]
    caps = [f"capacity-{i}" for i in range(capacity + 1)]
    init += [f"(capacity-predecessor {caps[i]} {caps[i + 1]})" for i in range(capacity)]
    trucks = [f"truck-{i}" for i in range(1, n_trucks + 1)]
    for tr in trucks:
        init += [f"(at {tr} {rng.choice(locs)})", f"(capacity {tr} {caps[-1]})"]
    packages = [f"package-{i}" for i in range(1, n_packages + 1)]
    goal = []
    for p in packages:
        a, b = rng.sample(locs, 2)
        init.append(f"(at {p} {a})")
        goal.append(f"(at {p} {b})")
    init.append("(= (total-cost) 0)")
    objects = [("location", locs), ("vehicle", trucks), ("package", packages),
               ("capacity-number", caps)]
    return objects, init, goal


def pegsol(seed, n_moves):
    """An English cross board; the initial position is made by n_moves reverse jumps from
    one peg in the centre."""
    rng = random.Random(seed)
    holes = [(r, c) for r in range(7) for c in range(7)
             if (2 <= r <= 4) or (2 <= c <= 4)]
    name = lambda p: f"pos-{p[0]}-{p[1]}"
    hole_set = set(holes)
    lines = []
    for (r, c) in holes:
        for dr, dc in ((0, 1), (1, 0), (0, -1), (-1, 0)):
            o, t = (r + dr, c + dc), (r + 2 * dr, c + 2 * dc)
            if o in hole_set and t in hole_set:
                lines.append(((r, c), o, t))
    occupied = {(3, 3)}
    for _ in range(n_moves):
        options = [(f, o, t) for (f, o, t) in lines
                   if t in occupied and o not in occupied and f not in occupied]
        f, o, t = rng.choice(options)
        occupied -= {t}
        occupied |= {f, o}
    init = [f"(IN-LINE {name(f)} {name(o)} {name(t)})" for f, o, t in lines]
    init += [f"(occupied {name(p)})" if p in occupied else f"(free {name(p)})" for p in holes]
    init += ["(move-ended)", "(= (total-cost) 0)"]
    goal = [f"(occupied {name(p)})" if p == (3, 3) else f"(free {name(p)})" for p in holes]
    goal.append("(move-ended)")
    return [("location", [name(p) for p in holes])], init, goal


def childsnack(seed, n_children, n_trays, n_tables, n_allergic, tray_home):
    rng = random.Random(seed)
    children = [f"child{i}" for i in range(1, n_children + 1)]
    breads = [f"bread{i}" for i in range(1, n_children + 1)]
    contents = [f"content{i}" for i in range(1, n_children + 1)]
    trays = [f"tray{i}" for i in range(1, n_trays + 1)]
    tables = [f"table{i}" for i in range(1, n_tables + 1)]
    sandwiches = [f"sandw{i}" for i in range(1, n_children + 2)]
    init = [f"(at {t} kitchen)" for t in trays]
    init += [f"(at_kitchen_bread {b})" for b in breads]
    init += [f"(at_kitchen_content {c})" for c in contents]
    init += [f"(no_gluten_bread {b})" for b in rng.sample(breads, n_allergic)]
    init += [f"(no_gluten_content {c})" for c in rng.sample(contents, n_allergic)]
    allergic = set(rng.sample(children, n_allergic))
    for c in children:
        init.append(f"(allergic_gluten {c})" if c in allergic else f"(not_allergic_gluten {c})")
        init.append(f"(waiting {c} {rng.choice(tables)})")
    init += [f"(notexist {s})" for s in sandwiches]
    goal = [f"(served {c})" for c in children]
    if tray_home:
        goal.append(f"(at {trays[0]} kitchen)")  # a domain constant in the goal
    objects = [("child", children), ("bread-portion", breads),
               ("content-portion", contents), ("tray", trays), ("place", tables),
               ("sandwich", sandwiches)]
    return objects, init, goal


def nomystery(seed, n_loc, n_packages, fuel):
    rng = random.Random(seed)
    locs = [f"l{i}" for i in range(n_loc)]
    levels = [f"level{i}" for i in range(fuel + 1)]
    edges = connected_graph(rng, n_loc, n_loc // 2)
    init = []
    for a, b in edges:
        cost = rng.randrange(1, 4)
        for x, y in ((a, b), (b, a)):
            init += [f"(connected {locs[x]} {locs[y]})", f"(fuelcost {levels[cost]} {locs[x]} {locs[y]})"]
    init += [f"(at t0 {locs[0]})", f"(fuel t0 {levels[fuel]})"]
    packages = [f"p{i}" for i in range(n_packages)]
    goal = []
    for p in packages:
        a, b = rng.sample(locs, 2)
        init.append(f"(at {p} {a})")
        goal.append(f"(at {p} {b})")
    for a in range(fuel + 1):
        for b in range(fuel + 1 - a):
            init.append(f"(sum {levels[a]} {levels[b]} {levels[a + b]})")
    objects = [("location", locs), ("fuellevel", levels), ("truck", ["t0"]),
               ("package", packages)]
    return objects, init, goal


def openstacks_domain(seed, n_orders, n_products):
    """IPC 2008 openstacks, sequenced STRIPS version: the instance (which order includes
    which product) lives in the domain, as one parameterless make-product-pN action per
    product and one ship-order-oN action per order over domain constants."""
    rng = random.Random(seed)
    orders = [f"o{i}" for i in range(1, n_orders + 1)]
    products = [f"p{i}" for i in range(1, n_products + 1)]
    includes = {o: sorted(rng.sample(products, rng.randrange(1, 3)), key=lambda p: int(p[1:]))
                for o in orders}
    for p in products:  # every product is ordered by someone
        if not any(p in ps for ps in includes.values()):
            includes[rng.choice(orders)].append(p)
    lines = [
        "; Openstacks (IPC 2008, sequential tracks), the sequenced STRIPS version",
        "; (openstacks-sequencedstrips-nonADL-nonNegated): the instance is compiled into the",
        "; domain. make-product-pN has no parameters and names domain constants only; opening",
        "; a stack costs 1, everything else is free. Written by generate.py.",
        "(define (domain openstacks-sequencedstrips)",
        "  (:requirements :typing :action-costs)",
        "  (:types order product count)",
        "  (:constants " + " ".join(products) + " - product " + " ".join(orders) + " - order)",
        "  (:predicates (includes ?o - order ?p - product) (waiting ?o - order)",
        "               (started ?o - order) (shipped ?o - order) (made ?p - product)",
        "               (not-made ?p - product) (stacks-avail ?s - count)",
        "               (next-count ?s ?ns - count))",
        "  (:functions (total-cost) - number)",
        "",
        "  (:action open-new-stack",
        "    :parameters (?open ?new-open - count)",
        "    :precondition (and (stacks-avail ?open) (next-count ?open ?new-open))",
        "    :effect (and (not (stacks-avail ?open)) (stacks-avail ?new-open)",
        "                 (increase (total-cost) 1)))",
        "",
        "  (:action start-order",
        "    :parameters (?o - order ?avail ?new-avail - count)",
        "    :precondition (and (waiting ?o) (stacks-avail ?avail) (next-count ?new-avail ?avail))",
        "    :effect (and (not (waiting ?o)) (started ?o) (not (stacks-avail ?avail))",
        "                 (stacks-avail ?new-avail)))",
    ]
    for p in products:
        needed = " ".join(f"(started {o})" for o in orders if p in includes[o])
        lines += ["", f"  (:action make-product-{p}", "    :parameters ()",
                  f"    :precondition (and (not-made {p}) {needed})",
                  f"    :effect (and (not (not-made {p})) (made {p})))"]
    for o in orders:
        made = " ".join(f"(made {p})" for p in includes[o])
        lines += ["", f"  (:action ship-order-{o}", "    :parameters (?avail ?new-avail - count)",
                  f"    :precondition (and (started {o}) {made} (stacks-avail ?avail)",
                  "                       (next-count ?avail ?new-avail))",
                  f"    :effect (and (not (started {o})) (shipped {o}) (not (stacks-avail ?avail))",
                  "                 (stacks-avail ?new-avail)))"]
    lines.append(")")
    return "\n".join(lines) + "\n", orders, products, includes


OPENSTACKS = openstacks_domain(7, 8, 8)


def openstacks(n_counts, only_some_orders):
    _, orders, products, includes = OPENSTACKS
    counts = [f"n{i}" for i in range(n_counts + 1)]
    wanted = orders[: len(orders) // 2] if only_some_orders else orders
    init = [f"(next-count {counts[i]} {counts[i + 1]})" for i in range(n_counts)]
    init.append("(stacks-avail n0)")
    init += [f"(waiting {o})" for o in orders]
    init += [f"(includes {o} {p})" for o in orders for p in includes[o]]
    init += [f"(not-made {p})" for p in products]
    init.append("(= (total-cost) 0)")
    goal = [f"(shipped {o})" for o in wanted]
    return [("count", counts)], init, goal


def scanalyzer(n_belts):
    """Belt i has an in and an out segment with one car each; belt 1 is where the analysis
    happens. The cars must all be analysed and end where they started."""
    ins = [f"seg-in-{i}" for i in range(1, n_belts + 1)]
    outs = [f"seg-out-{i}" for i in range(1, n_belts + 1)]
    cars = [f"car-in-{i}" for i in range(1, n_belts + 1)] + \
        [f"car-out-{i}" for i in range(1, n_belts + 1)]
    init = []
    for i in range(n_belts):
        init += [f"(CYCLE-2 {ins[i]} {outs[i]})", f"(on car-in-{i + 1} {ins[i]})",
                 f"(on car-out-{i + 1} {outs[i]})"]
        for j in range(n_belts):
            if i != j:
                init.append(f"(CYCLE-4 {ins[i]} {ins[j]} {outs[j]} {outs[i]})")
    init.append(f"(CYCLE-2-WITH-ANALYSIS {ins[0]} {outs[0]})")
    for j in range(1, n_belts):
        init.append(f"(CYCLE-4-WITH-ANALYSIS {ins[0]} {ins[j]} {outs[j]} {outs[0]})")
    init.append("(= (total-cost) 0)")
    goal = [f"(analyzed {c})" for c in cars]
    goal += [f"(on car-in-{i + 1} {ins[i]})" for i in range(n_belts)]
    goal += [f"(on car-out-{i + 1} {outs[i]})" for i in range(n_belts)]
    return [("segment", ins + outs), ("car", cars)], init, goal


PROBLEMS = {
    "rovers": ("Rover", False, [rovers(1, 1, 5, 2, 1, 1, 1), rovers(2, 2, 8, 3, 2, 2, 2),
                                rovers(3, 3, 12, 4, 3, 3, 3)]),
    "zenotravel": ("zeno-travel", False, [zenotravel(1, 1, 3, 3), zenotravel(2, 2, 5, 4),
                                          zenotravel(3, 3, 8, 6)]),
    "tpp": ("TPP-Propositional", False, [tpp(1, 2, 2, 1, 2), tpp(2, 3, 3, 1, 3),
                                         tpp(3, 4, 3, 2, 3, junction=True)]),
    "storage": ("Storage-Propositional", False, [storage(1, 1, 3, 2, 1), storage(2, 2, 2, 3, 1),
                                                 storage(3, 2, 3, 4, 2)]),
    "grid": ("GRID", False, [grid(1, 4, 3, 1), grid(2, 5, 4, 2), grid(3, 6, 5, 2)]),
    "parking": ("parking", True, [parking(1, 3, 4), parking(2, 4, 6), parking(3, 5, 8)]),
    "barman": ("barman", True, [barman(1, 1, 1), barman(2, 2, 2), barman(3, 2, 3)]),
    "floortile": ("floor-tile", True, [floortile(2, 2, [(0, 1)]), floortile(2, 3, [(0, 1), (0, 3)]),
                                      floortile(3, 3, [(0, 1), (0, 3)])]),
    "transport": ("transport", True, [transport(1, 5, 1, 2, 2), transport(2, 8, 2, 4, 2),
                                      transport(3, 12, 2, 6, 3)]),
    "pegsol": ("pegsolitaire-sequential", True, [pegsol(1, 4), pegsol(2, 8), pegsol(3, 12)]),
    "childsnack": ("child-snack", False, [childsnack(1, 3, 1, 2, 1, False),
                                          childsnack(2, 5, 2, 3, 2, True),
                                          childsnack(3, 8, 2, 3, 3, True)]),
    "nomystery": ("transport-strips", False, [nomystery(1, 4, 2, 12), nomystery(2, 6, 4, 20),
                                              nomystery(3, 8, 6, 30)]),
    "scanalyzer": ("scanalyzer3d", True, [scanalyzer(2), scanalyzer(3), scanalyzer(4)]),
    "openstacks": ("openstacks-sequencedstrips", True, [openstacks(8, True), openstacks(8, False),
                                                        openstacks(5, False)]),
}


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(root, "openstacks", "domain.pddl"), "w") as out:
        out.write(OPENSTACKS[0])
    for folder, (domain, metric, problems) in PROBLEMS.items():
        for k, (objects, init, goal) in enumerate(problems, start=1):
            text = fmt(f"{folder}-p{k:02d}", domain, objects, init, goal, metric)
            with open(os.path.join(root, folder, f"p{k:02d}.pddl"), "w") as out:
                out.write(f"; {folder} p{k:02d}, written by pddl/ipc-extra/generate.py\n" + text)


if __name__ == "__main__":
    main()
