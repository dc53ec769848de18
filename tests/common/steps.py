"""Communication-step sequences shared by the accuracy tests."""


def random_steps(rng, hold, t_end, h_min=1e-4, h_max=1e-2):
    """Communication steps drawn uniformly from [h_min, h_max] with `rng`
    (a random.Random with a committed seed); a step never crosses a hold
    point (where the inputs change), and every piece stays at least h_min
    long."""
    steps = []
    for _ in range(int(round(t_end / hold))):
        left = hold
        while left > 1e-12:
            h = rng.uniform(h_min, h_max)
            if left <= h_max and h > left - h_min:
                h = left
            elif left > h_max:
                h = min(h, left - h_min)
            steps.append(h)
            left -= h
    return steps
