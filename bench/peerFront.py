"""The dam-break front and column height of a peer code's fluid particles (bench/damBreak),
measured as NamiSPH's DamBreakFront measures its own: the farthest fluid particle within
5 dx of the floor and the highest within dx of the back wall, each + dx/2 (the particle's
own half spacing). Both peers put their first wall particles on the tank's faces, x = 0 and
z = 0, and the fluid a spacing off them: the faces the fluid sees lie half a spacing out."""


def front_and_height(xs, zs, dx):
    """(front, height) [m] from the back wall's and the floor's faces; 0 where none qualify."""
    face = 0.5 * dx
    floor = [x - face for x, z in zip(xs, zs) if z - face < 5 * dx]
    wall = [z - face for x, z in zip(xs, zs) if x - face < dx]
    front = max(floor) + 0.5 * dx if floor else 0.0
    height = max(wall) + 0.5 * dx if wall else 0.0
    return front, height
