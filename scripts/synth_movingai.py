#!/usr/bin/env python3
"""Writes seeded synthetic maps and scenarios in the MovingAI MAPF benchmark's format.

The benchmark's map classes we have no copy of, made from a seed (same seed, same files):
  empty-W-H          no obstacles
  random-W-H-P       P percent of the cells blocked (round(P/100 * W * H) cells, uniformly at random)
  maze-W-H-C         a perfect maze (one path between any two places: randomized depth-first search) of
                     corridors C cells wide between walls 1 cell wide
  room-W-H-S         rooms of (S-1) x (S-1) cells (S cells apart, as in the benchmark's room-32-32-4,
                     room-64-64-8) behind walls 1 cell thick; a door of 1 cell joins the rooms of a random
                     spanning tree, and every other pair of neighbouring rooms with --extra-doors chance
W is the width (columns), H the height (rows). Mazes and rooms fill the map from its top left corner; the
rows and columns left over (when W + 1 or H + 1 is not a multiple of C + 1 or S) stay blocked.

For NAME it writes DIR/NAME/NAME.map and DIR/NAME/NAME-random-I.scen for I = 1 .. --scens, the layout of
../shared/mapf-benchmark (scripts/plan_quality.sh --maps DIR finds them there). A .scen is "version 1",
then per agent: bucket, map file, width, height, start x, start y, goal x, goal y, optimal length, tab
separated, x the column and y the row (0 at the top), as in the benchmark: the optimal length is the
agent's shortest path alone with 8-connected moves (diagonals cost sqrt 2) that do not cut a blocked
cell's corner, the bucket that length / 4 rounded down. Starts are distinct, goals are distinct, no
agent's goal is its start, and all lie in the largest 4-connected free component (the same cells as the
largest 8-connected one without corner cutting, and those a disc robot of cdr_plan's --radius < 0.5
cell can reach: it cannot pass between two blocked cells that touch at a corner). The default number
of agents is the benchmark's: half the free cells, at most 1000.

Exit code 0, or 2 on bad arguments (the message names the argument).
"""

import argparse
import heapq
import math
import os
import random
import re
import sys

# cdr_plan's limits on an imported map (ompl_cdr/ScenarioLimits.h: maxMapSide, maxMapCells): larger maps
# would be written only to be refused.
MAX_SIDE = 8192
MAX_CELLS = 4194304
SQRT2 = math.sqrt(2.0)

CLASSES = {
    "empty": re.compile(r"^empty-(\d+)-(\d+)$"),
    "random": re.compile(r"^random-(\d+)-(\d+)-(\d+)$"),
    "maze": re.compile(r"^maze-(\d+)-(\d+)-(\d+)$"),
    "room": re.compile(r"^room-(\d+)-(\d+)-(\d+)$"),
}


class BadArgument(Exception):
    pass


def parse_name(name):
    """(class, width, height, parameter or None) of a map name, or BadArgument saying what is wrong."""
    for kind, pattern in CLASSES.items():
        m = pattern.match(name)
        if not m:
            continue
        width, height = int(m.group(1)), int(m.group(2))
        param = int(m.group(3)) if m.lastindex == 3 else None
        if width < 1 or height < 1:
            raise BadArgument(f"map '{name}': width and height must be at least 1")
        if width > MAX_SIDE or height > MAX_SIDE:
            raise BadArgument(f"map '{name}': a side may have at most {MAX_SIDE} cells (cdr_plan's limit)")
        if width * height > MAX_CELLS:
            raise BadArgument(f"map '{name}': {width} x {height} = {width * height} cells, more than the "
                              f"{MAX_CELLS} cdr_plan reads")
        if kind == "random" and not 0 <= param <= 99:
            raise BadArgument(f"map '{name}': the obstacle percentage must be 0 to 99")
        if kind == "maze" and not 1 <= param < min(width, height):
            raise BadArgument(f"map '{name}': the corridor width must be 1 to {min(width, height) - 1} "
                              f"(smaller than the map's sides)")
        if kind == "room" and not 2 <= param <= min(width, height) + 1:
            raise BadArgument(f"map '{name}': the room size must be 2 to {min(width, height) + 1} "
                              f"(rooms of size - 1 cells inside)")
        return kind, width, height, param
    raise BadArgument(f"map '{name}': not one of empty-W-H, random-W-H-P, maze-W-H-C, room-W-H-S "
                      f"(W, H, P, C, S whole numbers)")


def empty_map(width, height):
    return [[True] * width for _ in range(height)]


def random_map(width, height, percent, rnd):
    grid = empty_map(width, height)
    blocked = int(percent * width * height / 100.0 + 0.5)
    for cell in rnd.sample(range(width * height), blocked):
        grid[cell // width][cell % width] = False
    return grid


def cell_grid(width, height, pitch):
    """An all-blocked grid with the (pitch - 1)-wide cells of a maze or room layout carved out, and the
    number of those cells across and down."""
    across, down = (width + 1) // pitch, (height + 1) // pitch
    grid = [[False] * width for _ in range(height)]
    for cy in range(down):
        for cx in range(across):
            for y in range(cy * pitch, cy * pitch + pitch - 1):
                for x in range(cx * pitch, cx * pitch + pitch - 1):
                    grid[y][x] = True
    return grid, across, down


def wall_cells(a, b, pitch):
    """The cells of the wall between neighbouring layout cells a and b (each (cx, cy))."""
    (ax, ay), (bx, by) = a, b
    if ay == by:
        x = max(ax, bx) * pitch - 1
        return [(x, y) for y in range(ay * pitch, ay * pitch + pitch - 1)]
    y = max(ay, by) * pitch - 1
    return [(x, y) for x in range(ax * pitch, ax * pitch + pitch - 1)]


def neighbours(c, across, down):
    cx, cy = c
    return [(cx + dx, cy + dy) for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
            if 0 <= cx + dx < across and 0 <= cy + dy < down]


def maze_map(width, height, corridor, rnd):
    pitch = corridor + 1
    grid, across, down = cell_grid(width, height, pitch)
    # Randomized depth-first search (recursive backtracker): a spanning tree of long winding corridors.
    seen = {(0, 0)}
    stack = [(0, 0)]
    while stack:
        options = [n for n in neighbours(stack[-1], across, down) if n not in seen]
        if not options:
            stack.pop()
            continue
        nxt = rnd.choice(options)
        for x, y in wall_cells(stack[-1], nxt, pitch):
            grid[y][x] = True
        seen.add(nxt)
        stack.append(nxt)
    return grid


def room_map(width, height, size, extra_doors, rnd):
    grid, across, down = cell_grid(width, height, size)
    walls = [((cx, cy), n) for cy in range(down) for cx in range(across)
             for n in neighbours((cx, cy), across, down) if n > (cx, cy)]
    rnd.shuffle(walls)
    root = {}

    def find(c):
        while root.get(c, c) != c:
            root[c] = root.get(root[c], root[c])
            c = root[c]
        return c

    for a, b in walls:  # randomized Kruskal: the tree's doors first, then the extra ones
        ra, rb = find(a), find(b)
        tree = ra != rb
        extra = rnd.random() < extra_doors
        if tree or extra:
            root[ra] = rb
            x, y = rnd.choice(wall_cells(a, b, size))
            grid[y][x] = True
    return grid


def largest_component(grid):
    """The cells of the largest 4-connected free component, row-major (ties: the one met first)."""
    height, width = len(grid), len(grid[0])
    label = [[-1] * width for _ in range(height)]
    best = []
    for sy in range(height):
        for sx in range(width):
            if not grid[sy][sx] or label[sy][sx] >= 0:
                continue
            label[sy][sx] = 0
            stack, cells = [(sx, sy)], []
            while stack:
                x, y = stack.pop()
                cells.append((x, y))
                for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                    if 0 <= nx < width and 0 <= ny < height and grid[ny][nx] and label[ny][nx] < 0:
                        label[ny][nx] = 0
                        stack.append((nx, ny))
            if len(cells) > len(best):
                best = cells
    return sorted(best, key=lambda c: (c[1], c[0]))


def octile(dx, dy):
    dx, dy = abs(dx), abs(dy)
    return max(dx, dy) + (SQRT2 - 1.0) * min(dx, dy)


def shortest_length(grid, start, goal):
    """The octile length of the shortest 8-connected path without corner cutting (A*, the octile distance
    as its consistent heuristic, so the first time the goal leaves the queue its length is exact)."""
    height, width = len(grid), len(grid[0])
    gx, gy = goal
    best = {start: 0.0}
    queue = [(octile(start[0] - gx, start[1] - gy), 0.0, start)]
    while queue:
        _, g, (x, y) = heapq.heappop(queue)
        if (x, y) == goal:
            return g
        if g > best[(x, y)]:
            continue
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                nx, ny = x + dx, y + dy
                if (dx == 0 and dy == 0) or not (0 <= nx < width and 0 <= ny < height) or not grid[ny][nx]:
                    continue
                if dx != 0 and dy != 0 and not (grid[y][nx] and grid[ny][x]):
                    continue  # a diagonal step needs both cells beside it free
                ng = g + (SQRT2 if dx != 0 and dy != 0 else 1.0)
                if ng < best.get((nx, ny), math.inf):
                    best[(nx, ny)] = ng
                    heapq.heappush(queue, (ng + octile(nx - gx, ny - gy), ng, (nx, ny)))
    raise AssertionError(f"no path from {start} to {goal} in one component")


def read_map(path):
    """A MovingAI .map's passable cells (for --check-scen)."""
    with open(path) as f:
        lines = f.read().splitlines()
    height = int(lines[1].split()[1])
    width = int(lines[2].split()[1])
    return [[ch in ".GS" for ch in row[:width]] for row in lines[4:4 + height]]


def write_map(path, grid):
    with open(path, "w") as f:
        f.write(f"type octile\nheight {len(grid)}\nwidth {len(grid[0])}\nmap\n")
        for row in grid:
            f.write("".join("." if free else "@" for free in row) + "\n")


def write_scen(path, map_file, grid, component, agents, rnd):
    height, width = len(grid), len(grid[0])
    starts, goals = list(component), list(component)
    with open(path, "w") as f:
        f.write("version 1\n")
        for _ in range(agents):
            # Draw without replacement, by swapping the drawn cell to the end; a goal is drawn again when it
            # is the agent's own start (there are always two left: agents <= component size - 1).
            i = rnd.randrange(len(starts))
            starts[i], starts[-1] = starts[-1], starts[i]
            start = starts.pop()
            while True:
                j = rnd.randrange(len(goals))
                if goals[j] != start:
                    break
            goals[j], goals[-1] = goals[-1], goals[j]
            goal = goals.pop()
            length = shortest_length(grid, start, goal)
            f.write(f"{int(length // 4)}\t{map_file}\t{width}\t{height}\t{start[0]}\t{start[1]}\t"
                    f"{goal[0]}\t{goal[1]}\t{length:.8f}\n")


def generate(name, out, seed, scens, agents, extra_doors):
    kind, width, height, param = parse_name(name)
    rnd = random.Random(f"{seed}:{name}:map")  # a str seed is hashed with SHA-512: the same on every run
    if kind == "empty":
        grid = empty_map(width, height)
    elif kind == "random":
        grid = random_map(width, height, param, rnd)
    elif kind == "maze":
        grid = maze_map(width, height, param, rnd)
    else:
        grid = room_map(width, height, param, extra_doors, rnd)
    component = largest_component(grid)
    free = sum(map(sum, grid))
    count = min(1000, len(component) // 2) if agents is None else agents
    if len(component) < 2:
        raise BadArgument(f"map '{name}': its largest free component has {len(component)} cell(s): no room "
                          f"for an agent whose goal is not its start")
    if count > len(component) - 1:
        raise BadArgument(f"map '{name}': --agents {count}: its largest free component has {len(component)} "
                          f"cells, room for at most {len(component) - 1} agents")
    folder = os.path.join(out, name)
    os.makedirs(folder, exist_ok=True)
    write_map(os.path.join(folder, name + ".map"), grid)
    for i in range(1, scens + 1):
        write_scen(os.path.join(folder, f"{name}-random-{i}.scen"), name + ".map", grid, component, count,
                   random.Random(f"{seed}:{name}:scen{i}"))
    print(f"{name}: {width} x {height}, {free} free cells, largest component {len(component)}, "
          f"{count} agents x {scens} scens -> {folder}")


def check_scen(map_path, scen_path):
    """Recomputes every optimal length of a .scen (e.g. the benchmark's own) and counts the mismatches."""
    grid = read_map(map_path)
    worst, bad, total = 0.0, 0, 0
    with open(scen_path) as f:
        for line in f.read().splitlines()[1:]:
            fields = line.split("\t")
            sx, sy, gx, gy = map(int, fields[4:8])
            listed = float(fields[8])
            length = shortest_length(grid, (sx, sy), (gx, gy))
            total += 1
            worst = max(worst, abs(length - listed))
            if abs(length - listed) > 1e-6 or int(fields[0]) != int(length // 4):
                bad += 1
    print(f"{scen_path}: {total} agents, {bad} with another length or bucket, largest difference {worst:.2e}")
    return bad


def main():
    parser = argparse.ArgumentParser(
        prog="synth_movingai.py", formatter_class=argparse.RawDescriptionHelpFormatter,
        description=__doc__.split("\n\n")[0],
        epilog="\n\n".join(__doc__.split("\n\n")[1:]))
    parser.add_argument("names", nargs="*", metavar="NAME",
                        help="maps to write, e.g. empty-32-32 random-64-64-10 maze-32-32-2 room-32-32-4")
    parser.add_argument("--out", help="folder to write into (NAME/NAME.map, NAME/NAME-random-I.scen)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the maps and scens (default 1)")
    parser.add_argument("--scens", type=int, default=5, help="scens per map, -random-1 .. -random-N (default 5)")
    parser.add_argument("--agents", type=int,
                        help="agents per scen (default: half the largest component's cells, at most 1000)")
    parser.add_argument("--extra-doors", type=float, default=0.5,
                        help="room maps: chance of a door between neighbouring rooms off the spanning tree "
                             "(default 0.5)")
    parser.add_argument("--check-scen", nargs=2, metavar=("MAP", "SCEN"),
                        help="instead: recompute a .scen's optimal lengths and buckets on its map; exit 1 when "
                             "any differs")
    args = parser.parse_args()
    if args.check_scen:
        if args.names:
            parser.error("--check-scen takes no map names")
        for path in args.check_scen:
            if not os.path.isfile(path):
                parser.error(f"--check-scen: no file {path}")
        return 1 if check_scen(*args.check_scen) else 0
    if not args.names:
        parser.error("give at least one map NAME (or --check-scen MAP SCEN)")
    if not args.out:
        parser.error("--out DIR is needed")
    if args.scens < 1:
        parser.error(f"--scens {args.scens}: must be at least 1")
    if args.agents is not None and args.agents < 1:
        parser.error(f"--agents {args.agents}: must be at least 1")
    if not 0.0 <= args.extra_doors <= 1.0:
        parser.error(f"--extra-doors {args.extra_doors}: must be a chance from 0 to 1")
    try:
        for name in args.names:
            parse_name(name)  # every name checked before any file is written
        for name in args.names:
            generate(name, args.out, args.seed, args.scens, args.agents, args.extra_doors)
    except BadArgument as e:
        parser.error(str(e))
    except OSError as e:
        print(f"synth_movingai.py: {e.filename}: {e.strerror}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
