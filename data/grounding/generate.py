#!/usr/bin/env python3
"""Deterministic generator of the grounding dev set (DESIGN.md section 4, ambiguity format).

Writes data/grounding/dev.jsonl: scenes with dense-caption realism (duplicate
proposals of one object with jittered boxes and varied wording, lexical variants,
partial and disjoint attribute mentions, rare wrong attributes, background and
hallucinated captions, unbounded logit scores) and instructions over them.

The gold state of an item is derived from the scene's GROUND-TRUTH objects (what a
careful person sees: the instances of the asked object and their attributes), using
the DESIGN.md section 3 rules -- never from the grounding algorithm. Every
ground-truth attribute of an object is mentioned by at least one of its captions,
so the scene shows what the gold assumes.

Split: whole scenes go to "val" (10%, for tuning) or "test"; see SPLIT below.

Usage: python3 data/grounding/generate.py [--out data/grounding/dev.jsonl] [--seed 7]
"""
import argparse
import json
import random

# ---------------------------------------------------------------------------
# Hand-written material.
# Object types: name (used by people), captioner nouns (what a dense captioner
# says for it), allowed attribute values per kind, size class, flags.
#   size: s (small, 30-90 px), m (medium 70-180), l (large 150-380)
#   device: can be switched (change_state); big: a place to go to (motion)
#   check: states a person may check (check_state)
OBJECTS = {
    "cup": dict(say=["cup", "mug"], cap=["cup", "mug", "coffee mug", "cup"], size="s",
                colour=["red", "blue", "white", "green", "yellow", "black", "pink"],
                material=["ceramic", "plastic", "glass"], check=["empty", "clean", "full"]),
    "bottle": dict(say=["bottle"], cap=["bottle", "bottle", "water bottle"], size="s",
                   colour=["green", "blue", "red", "white", "brown"],
                   material=["plastic", "glass"], check=["empty", "open", "closed"]),
    "bowl": dict(say=["bowl"], cap=["bowl", "bowl", "bowl"], size="s",
                 colour=["white", "blue", "red", "green", "orange"],
                 material=["ceramic", "plastic", "wooden", "metal"], check=["empty", "clean", "full"]),
    "plate": dict(say=["plate"], cap=["plate", "plate", "plate"], size="s",
                  colour=["white", "blue", "black", "yellow"], material=["ceramic", "plastic"],
                  check=["clean", "dirty"]),
    "kettle": dict(say=["kettle"], cap=["kettle", "tea kettle"], size="s",
                   colour=["silver", "black", "white", "red"], material=["metal", "plastic"],
                   device=True, check=["on", "off", "hot"]),
    "toaster": dict(say=["toaster"], cap=["toaster"], size="s", colour=["silver", "black", "red", "white"],
                    material=["metal"], device=True, check=["on", "off"]),
    "microwave": dict(say=["microwave"], cap=["microwave", "microwave oven"], size="m",
                      colour=["white", "black", "silver"], device=True, check=["on", "off", "open"]),
    "fridge": dict(say=["fridge", "refrigerator"], cap=["refrigerator", "fridge"], size="l",
                   colour=["white", "silver", "black"], big=True, check=["open", "closed"]),
    "pan": dict(say=["pan", "frying pan"], cap=["pan", "frying pan", "pan"], size="s",
                colour=["black", "silver", "red"], material=["metal"], check=["clean", "dirty"]),
    "jar": dict(say=["jar"], cap=["jar", "jar"], size="s",
                colour=["red", "yellow", "brown", "white"], material=["glass", "plastic"],
                check=["empty", "open", "closed"]),
    "box": dict(say=["box"], cap=["box", "box", "carton"], size="m",
                colour=["brown", "white", "red", "blue"], material=["cardboard", "wooden", "plastic"],
                check=["open", "empty"]),
    "bag": dict(say=["bag"], cap=["bag", "bag", "handbag"], size="m",
                colour=["black", "brown", "red", "blue", "white"], material=["leather", "plastic", "paper"],
                check=["empty", "open"]),
    "backpack": dict(say=["backpack"], cap=["backpack", "back pack", "backpack"], size="m",
                     colour=["black", "blue", "red", "green", "grey"], check=["open"]),
    "book": dict(say=["book"], cap=["book", "book", "novel"], size="s",
                 colour=["red", "blue", "green", "black", "yellow", "white"], check=["open", "closed"]),
    "laptop": dict(say=["laptop"], cap=["laptop", "laptop computer", "laptop"], size="m",
                   colour=["black", "silver", "white", "grey"], device=True, check=["on", "off", "open"]),
    "lamp": dict(say=["lamp"], cap=["lamp", "lamp", "table lamp"], size="m",
                 colour=["white", "black", "red", "yellow", "green"], material=["metal", "glass"],
                 device=True, check=["on", "off"]),
    "tv": dict(say=["tv", "television"], cap=["television", "tv", "tv", "television set"], size="l",
               colour=["black", "silver", "grey"], device=True, big=True, check=["on", "off"]),
    "remote": dict(say=["remote", "remote control"], cap=["remote control", "remote", "remote"],
                   size="s", colour=["black", "white", "grey", "silver"]),
    "pillow": dict(say=["pillow", "cushion"], cap=["pillow", "cushion", "pillow"], size="m",
                   colour=["white", "red", "blue", "yellow", "green", "grey", "orange"],
                   pattern=["striped", "floral", "checkered"]),
    "blanket": dict(say=["blanket"], cap=["blanket", "blanket"], size="l",
                    colour=["blue", "grey", "red", "white", "brown"], pattern=["striped", "checkered"],
                    material=["wool", "cotton"], check=["folded"]),
    "vase": dict(say=["vase"], cap=["vase", "flower vase", "vase"], size="s",
                 colour=["white", "blue", "red", "green"], material=["glass", "ceramic"],
                 check=["empty", "full"]),
    "plant": dict(say=["plant"], cap=["plant", "potted plant", "house plant", "plant"], size="m",
                  colour=["green"], size_attr=["small", "large"]),
    "chair": dict(say=["chair"], cap=["chair", "chair"], size="l",
                  colour=["brown", "black", "white", "red", "blue"], material=["wooden", "plastic", "metal"],
                  big=True),
    "armchair": dict(say=["armchair"], cap=["armchair", "arm chair", "armchair"], size="l",
                     colour=["brown", "red", "grey", "blue", "green"], material=["leather", "fabric"],
                     big=True),
    "sofa": dict(say=["sofa", "couch"], cap=["couch", "sofa", "couch"], size="l",
                 colour=["grey", "brown", "red", "blue", "black", "white"], material=["leather", "fabric"],
                 big=True),
    "clock": dict(say=["clock"], cap=["clock", "wall clock", "clock"], size="s",
                  colour=["white", "black", "silver", "gold"], shape=["round", "square"]),
    "picture": dict(say=["picture", "painting"], cap=["picture", "painting", "picture"], size="m",
                    colour=["black", "white", "blue", "red"]),
    "towel": dict(say=["towel"], cap=["towel", "towel", "bath towel"], size="m",
                  colour=["white", "blue", "pink", "green", "yellow", "red"], pattern=["striped"],
                  check=["folded", "dry", "wet"]),
    "toothbrush": dict(say=["toothbrush"], cap=["toothbrush", "tooth brush"], size="s",
                       colour=["blue", "pink", "green", "white", "red"]),
    "soap": dict(say=["soap"], cap=["soap", "soap"], size="s",
                 colour=["white", "pink", "green", "yellow"], check=["empty"]),
    "toilet paper": dict(say=["toilet paper"], cap=["toilet paper", "toilet roll", "toilet paper"],
                         size="s", colour=["white", "pink"]),
    "shoe": dict(say=["shoe"], cap=["shoe", "shoe", "sneaker"], size="s",
                 colour=["black", "white", "brown", "red", "blue"], material=["leather"]),
    "jacket": dict(say=["jacket"], cap=["jacket", "coat", "jacket"], size="m",
                   colour=["black", "blue", "red", "brown", "green"], material=["leather", "denim"]),
    "hat": dict(say=["hat"], cap=["hat", "hat", "cap"], size="s", colour=["black", "red", "white", "blue"],
                material=["straw", "wool"]),
    "umbrella": dict(say=["umbrella"], cap=["umbrella"], size="m", colour=["black", "red", "blue", "yellow"],
                     check=["open", "closed"]),
    "phone": dict(say=["phone", "mobile phone"], cap=["cell phone", "phone", "mobile phone"], size="s",
                  colour=["black", "white", "silver", "gold"], device=True, check=["on", "off"]),
    "keyboard": dict(say=["keyboard"], cap=["keyboard", "computer keyboard", "keyboard"], size="s",
                     colour=["black", "white", "grey"]),
    "monitor": dict(say=["monitor", "screen"], cap=["monitor", "computer monitor", "screen"], size="m",
                    colour=["black", "white", "silver"], device=True, check=["on", "off"]),
    "fan": dict(say=["fan"], cap=["fan", "electric fan", "fan"], size="m", colour=["white", "black", "blue"],
                device=True, check=["on", "off"]),
    "printer": dict(say=["printer"], cap=["printer", "printer"], size="m", colour=["white", "black", "grey"],
                    device=True, check=["on", "off"]),
    "radio": dict(say=["radio"], cap=["radio", "radio"], size="s", colour=["black", "silver", "red", "brown"],
                  device=True, check=["on", "off"]),
    "basket": dict(say=["basket"], cap=["basket", "basket"], size="m",
                   colour=["brown", "white", "red"], material=["wicker", "plastic"], check=["empty", "full"]),
    "bucket": dict(say=["bucket"], cap=["bucket", "pail", "bucket"], size="m",
                   colour=["red", "blue", "yellow", "green", "grey"], material=["plastic", "metal"],
                   check=["empty", "full"]),
    "teddy bear": dict(say=["teddy bear"], cap=["teddy bear", "stuffed bear", "teddy bear"], size="s",
                       colour=["brown", "white", "pink"], size_attr=["small", "big"]),
    "ball": dict(say=["ball"], cap=["ball", "ball"], size="s", colour=["red", "blue", "yellow", "white", "green"],
                 size_attr=["small", "big"]),
    "bin": dict(say=["trash can", "bin"], cap=["trash can", "garbage can", "bin"], size="m",
                colour=["grey", "black", "blue", "white", "green"], material=["metal", "plastic"],
                check=["empty", "full"]),
    "mirror": dict(say=["mirror"], cap=["mirror", "mirror"], size="m", shape=["round", "square", "oval"]),
    "candle": dict(say=["candle"], cap=["candle", "candle"], size="s", colour=["white", "red", "yellow", "purple"],
                   check=["lit"]),
    "coffee maker": dict(say=["coffee maker", "coffee machine"], cap=["coffee maker", "coffee machine"],
                         size="m", colour=["black", "silver", "red"], device=True, check=["on", "off"]),
    "washing machine": dict(say=["washing machine"], cap=["washing machine", "washer"], size="l",
                            colour=["white", "silver"], device=True, big=True, check=["on", "off", "open"]),
    "coffee table": dict(say=["coffee table"], cap=["coffee table", "coffee table"], size="l",
                         colour=["brown", "black", "white"], material=["wooden", "glass"], big=True),
    "desk": dict(say=["desk"], cap=["desk", "desk"], size="l", colour=["brown", "white", "black"],
                 material=["wooden", "metal"], big=True),
    "bicycle": dict(say=["bicycle", "bike"], cap=["bike", "bicycle"], size="l",
                    colour=["red", "blue", "black", "green"], big=True),
    "bench": dict(say=["bench"], cap=["bench", "bench"], size="l", colour=["brown", "white", "black"],
                  material=["wooden", "metal"], big=True),
    "guitar": dict(say=["guitar"], cap=["guitar", "acoustic guitar", "guitar"], size="m",
                   colour=["brown", "black", "red", "white"]),
    "scissors": dict(say=["scissors"], cap=["scissors"], size="s",
                     colour=["red", "black", "blue", "orange"]),
}

# Scene types: typical objects, landmarks (surfaces captions mention) and background captions.
SCENES = {
    "kitchen": dict(objects=["cup", "bottle", "bowl", "plate", "kettle", "toaster", "microwave", "fridge", "pan",
                             "jar", "coffee maker", "bin", "plant", "chair", "radio", "towel"],
                    landmarks=["counter", "table", "shelf", "stove", "sink"],
                    background=["white tiled wall", "a window with white curtains", "a wooden cabinet",
                                "the floor is tiled", "a light on the ceiling", "a silver faucet",
                                "a white cabinet door", "the wall is white", "a black stove top",
                                "a wooden counter top", "a kitchen sink", "a white ceiling"]),
    "living room": dict(objects=["sofa", "armchair", "pillow", "blanket", "tv", "remote", "lamp", "vase", "plant",
                                 "clock", "picture", "book", "coffee table", "cup", "candle", "guitar", "fan"],
                        landmarks=["table", "shelf", "floor", "sofa", "cabinet"],
                        background=["a white wall", "a large window", "brown wooden floor", "a rug on the floor",
                                    "the curtains are white", "a light on the ceiling", "a white door",
                                    "a fireplace", "the ceiling is white", "a shadow on the wall",
                                    "a beige carpet", "a wooden shelf"]),
    "bedroom": dict(objects=["pillow", "blanket", "lamp", "clock", "book", "phone", "shoe", "jacket", "hat",
                             "bag", "teddy bear", "mirror", "chair", "fan", "candle", "picture", "cup"],
                    landmarks=["bed", "nightstand", "floor", "dresser", "shelf"],
                    background=["a white bed sheet", "a wooden bed frame", "a window with blinds",
                                "the wall is blue", "a light on the ceiling", "a wooden dresser",
                                "a closet door", "a white headboard", "a carpet on the floor",
                                "a curtain on the window", "a wooden floor"]),
    "office": dict(objects=["laptop", "monitor", "keyboard", "printer", "phone", "cup", "book", "lamp", "chair",
                            "desk", "plant", "bin", "bag", "scissors", "clock", "bottle"],
                   landmarks=["desk", "table", "shelf", "floor", "cabinet"],
                   background=["a white wall", "a window with blinds", "a grey carpet", "a filing cabinet",
                               "a light on the ceiling", "a white board on the wall", "cables on the floor",
                               "a poster on the wall", "the ceiling is white"]),
    "bathroom": dict(objects=["towel", "toothbrush", "soap", "toilet paper", "mirror", "bin", "bottle",
                              "basket", "candle", "plant", "cup", "bucket"],
                     landmarks=["sink", "counter", "shelf", "floor", "bathtub"],
                     background=["white tiled wall", "a white toilet", "a shower curtain", "a white bathtub",
                                 "the floor is tiled", "a light above the mirror", "a silver faucet",
                                 "a white sink", "a towel rack", "a tiled floor"]),
    "dining room": dict(objects=["plate", "cup", "bowl", "bottle", "vase", "candle", "chair", "lamp", "picture",
                                 "clock", "plant", "basket", "jar"],
                        landmarks=["table", "shelf", "floor", "cabinet", "counter"],
                        background=["a white tablecloth", "a wooden floor", "a chandelier", "a large window",
                                    "the wall is yellow", "a wooden cabinet", "a white ceiling",
                                    "a light on the ceiling", "a rug under the table", "a glass door"]),
    "kids room": dict(objects=["teddy bear", "ball", "book", "backpack", "lamp", "pillow", "chair", "box",
                               "basket", "blanket", "clock", "shoe", "hat"],
                      landmarks=["bed", "floor", "shelf", "desk", "table"],
                      background=["a colorful rug", "the wall is pink", "a window", "a white ceiling",
                                  "a wooden floor", "a light on the ceiling",
                                  "a poster on the wall", "a bunk bed", "a white door"]),
    "garage": dict(objects=["bicycle", "bucket", "box", "bin", "ball", "shoe", "jacket", "umbrella", "bench",
                            "radio", "bag", "basket"],
                   landmarks=["floor", "shelf", "workbench", "table", "rack"],
                   background=["a concrete floor", "a garage door", "a grey wall", "a light on the ceiling",
                               "tools on the wall", "a wooden shelf", "a car tire", "a window",
                               "a metal rack", "an oil stain on the floor"]),
    "hallway": dict(objects=["shoe", "jacket", "umbrella", "hat", "bag", "mirror", "lamp", "bench", "plant",
                             "picture", "basket", "clock", "backpack"],
                    landmarks=["floor", "bench", "shelf", "cabinet", "rack"],
                    background=["a white door", "a wooden floor", "a light on the ceiling", "the wall is white",
                                "a coat hook on the wall", "a door mat", "a staircase", "a long corridor",
                                "a window next to the door", "a white ceiling"]),
    "laundry room": dict(objects=["washing machine", "basket", "towel", "bucket", "bottle", "bin", "box",
                                  "jacket", "blanket", "fan"],
                         landmarks=["floor", "shelf", "counter", "rack", "table"],
                         background=["a white wall", "a tiled floor", "a light on the ceiling", "pipes on the wall",
                                     "a white cabinet", "a window", "a drying rack", "a white door",
                                     "the ceiling is white", "a sink"]),
    "study": dict(objects=["book", "lamp", "laptop", "cup", "desk", "chair", "clock", "plant", "picture",
                           "radio", "guitar", "phone", "scissors", "backpack"],
                  landmarks=["desk", "shelf", "table", "floor", "cabinet"],
                  background=["a bookshelf full of books", "a wooden floor", "a window with curtains",
                              "a light on the ceiling", "the wall is green", "a rug on the floor",
                              "a white ceiling", "a map on the wall", "a wooden cabinet"]),
    "porch": dict(objects=["chair", "bench", "plant", "umbrella", "shoe", "bucket", "basket", "lamp", "ball",
                           "bicycle", "candle"],
                  landmarks=["floor", "table", "railing", "step", "bench"],
                  background=["a wooden railing", "a brick wall", "the sky is blue", "a wooden deck",
                              "green grass", "a white door", "a window", "a tree in the distance",
                              "a light on the wall", "stone steps"]),
}

LANDMARK_ATTR = {"counter": ["white", "wooden", "marble"], "table": ["wooden", "white", "brown", "glass"],
                 "shelf": ["wooden", "white"], "floor": ["wooden", "tiled"], "desk": ["wooden", "white"],
                 "bed": ["white", "large"], "cabinet": ["wooden", "white"]}

# Instruction templates per task type; {a} is the argument noun phrase.
# The role of the visually grounded argument per task (DESIGN.md section 4).
TASKS = {
    "bringing": ("object", ["bring me {a}", "bring {a} to me", "please bring me {a} from the {room}",
                            "could you bring me {a}", "fetch {a} for me", "get me {a} from the {lm}",
                            "bring {a} to the {room}", "can you get me {a}"]),
    "taking": ("object", ["take {a}", "take {a} from the {lm}", "pick up {a}", "grab {a} from the {lm}",
                          "please take {a}", "pick up {a} from the {lm}"]),
    "placing": ("object", ["put {a} on the {lm}", "place {a} on the {lm}", "put {a} in the {lm}",
                           "please place {a} next to the {lm}", "move {a} to the {lm}", "set {a} on the {lm}"]),
    "searching": ("object", ["find {a}", "look for {a} in the {room}", "search for {a}", "can you find {a}",
                             "please look for {a}", "locate {a} in the {room}"]),
    "change_state": ("device", ["turn on {a}", "switch off {a}", "turn off {a}", "please switch on {a}",
                                "could you turn off {a}", "switch {a} on"]),
    "check_state": ("object", ["check if {a} is {st}", "check whether {a} is {st}", "see if {a} is {st}",
                               "please check if {a} is {st}", "can you check whether {a} is {st}"]),
    "motion": ("goal", ["go to {a}", "move to {a}", "walk to {a}", "go next to {a}", "please go to {a}",
                        "come to {a}", "go over to {a}"]),
}
STATES = ["NQ", "AA", "IMA", "AM", "ANF", "AOA", "NF"]
KINDS = ["colour", "material", "size_attr", "pattern", "shape"]
KIND_NAME = {"colour": "colour", "material": "material", "size_attr": "size", "pattern": "pattern",
             "shape": "shape"}
SPLIT_EVERY = 10  # Every 10th scene (by index) is a validation scene: 10% of the scenes.

# Types a person would not confuse but WordNet links (hypernyms, near siblings):
# never put two related types in one scene, never ask for an absent type whose
# relative is present (the gold would be arguable).
RELATED = {"armchair": ["chair", "sofa"], "chair": ["armchair", "bench"], "bench": ["chair"],
           "sofa": ["armchair"], "coffee table": ["desk"], "desk": ["coffee table"], "vase": ["jar"],
           "jar": ["vase", "bottle"], "bottle": ["jar"], "bag": ["backpack", "basket"], "backpack": ["bag"],
           "tv": ["monitor", "laptop"], "monitor": ["tv", "laptop"], "laptop": ["monitor", "tv"],
           "bin": ["bucket", "basket"], "bucket": ["bin"], "basket": ["bin", "bag"], "cup": ["bowl"],
           "bowl": ["cup", "plate"], "plate": ["bowl"], "picture": ["mirror"], "mirror": ["picture"],
           "phone": ["radio"], "radio": ["phone"], "shoe": [], "hat": [], "jacket": []}


def related(a, b):
    return a == b or b in RELATED.get(a, []) or a in RELATED.get(b, [])


# ---------------------------------------------------------------------------
# Ground truth and the gold rules (DESIGN.md section 3) over ground-truth attributes.

def gold_state(instances, arg_attrs):
    """instances: list of dicts kind -> value (ground-truth attributes of the asked
    object's instances). arg_attrs: list of (kind, value)."""
    if not instances:
        return "NF"

    def check(inst):
        matched = conflict = False
        for kind, value in arg_attrs:
            if kind in inst:
                if set(value.split(" and ")) & set(inst[kind].split(" and ")):
                    matched = True
                else:
                    conflict = True
        return matched, conflict

    def told_apart(group, ignore):
        keys = set()
        nonempty = False
        for inst in group:
            k = tuple(sorted((kd, v) for kd, v in inst.items() if (kd, v) not in ignore))
            nonempty |= bool(k)
            keys.add(k)
        return nonempty and len(keys) > 1

    if len(instances) == 1:
        inst = instances[0]
        if not arg_attrs:
            return "NQ" if not inst else "IMA"
        matched, conflict = check(inst)
        if conflict:
            return "AM"
        return "NQ" if matched else "ANF"
    if not arg_attrs:
        return "AA" if told_apart(instances, set()) else "AOA"
    agreeing = [i for i in instances if check(i) == (True, False)]
    if len(agreeing) == 1:
        return "NQ"
    if agreeing:
        return "AA" if told_apart(agreeing, set(arg_attrs)) else "AOA"
    return "AA" if told_apart(instances, set()) else "AOA"


def kinds_of(name):
    return [k for k in KINDS if k in OBJECTS[name]]


def make_instances(rng, name, config):
    """Ground-truth attribute dicts of the instances of one object type."""
    obj = OBJECTS[name]
    kinds = kinds_of(name)

    def random_attrs(n_kinds):
        chosen = rng.sample(kinds, min(n_kinds, len(kinds)))
        return {k: rng.choice(obj[k]) for k in chosen}

    def two_colour(attrs):
        # Some objects are two-coloured: "red and white" (DESIGN.md section 3).
        if "colour" in attrs and rng.random() < 0.2:
            accent = "white" if attrs["colour"] != "white" else "black"
            attrs["colour"] = f"{attrs['colour']} and {accent}"
        return attrs

    if config == "single-plain":
        return [{}]
    if config == "single-attr":
        return [two_colour(random_attrs(rng.choice([1, 1, 2])))]
    n = rng.choice([2, 2, 3])
    if config == "multi-none":
        return [{} for _ in range(n)]
    if config == "multi-same":
        base = two_colour(random_attrs(1))
        return [dict(base) for _ in range(n)]
    if config == "multi-distinct":
        kind = "colour" if "colour" in obj and len(obj["colour"]) >= n else kinds[0]
        values = rng.sample(obj[kind], min(n, len(obj[kind])))
        return [{kind: v} for v in values]
    if config == "multi-partial":
        # Share one attribute, differ in another kind (e.g. red plastic vs red ceramic).
        if len(kinds) >= 2 and all(len(obj[k]) >= 2 for k in kinds[:2]):
            k1, k2 = kinds[0], kinds[1]
            shared = rng.choice(obj[k1])
            values = rng.sample(obj[k2], 2)
            return [{k1: shared, k2: values[0]}, {k1: shared, k2: values[1]}]
        return make_instances(rng, name, "multi-distinct")
    raise ValueError(config)


# ---------------------------------------------------------------------------
# Captions.

def article(word):
    return "an" if word[0] in "aeiou" else "a"


def attr_phrase(attrs):
    """Attribute words in English order: size, pattern/shape, colour, material."""
    order = ["size_attr", "shape", "pattern", "colour", "material"]
    return [attrs[k] for k in order if k in attrs]


def caption_for(rng, name, mention, landmark, landmark_attr):
    obj = OBJECTS[name]
    noun = rng.choice(obj["cap"])
    words = attr_phrase(mention)
    style = rng.random()
    if words and style < 0.12 and len(words) == 1:
        return f"the {noun} is {words[0]}"
    head = " ".join(words + [noun])
    r = rng.random()
    if obj["size"] == "l":
        r = r * 0.55  # Furniture and appliances stand on the floor: no "on the shelf".
    if r < 0.35:
        text = f"{article(head)} {head}"
    elif r < 0.55:
        text = head
    elif r < 0.8:
        lm = f"{landmark_attr} {landmark}" if landmark_attr else landmark
        text = f"{article(head)} {head} on the {lm}"
    else:
        text = f"{article(head)} {head} on {article(landmark)} {landmark}"
    return text


def jitter(rng, box, amount):
    x, y, w, h = box
    dx, dy = rng.uniform(-amount, amount) * w, rng.uniform(-amount, amount) * h
    sw, sh = rng.uniform(1 - amount, 1 + amount), rng.uniform(1 - amount, 1 + amount)
    return [round(x + dx, 1), round(y + dy, 1), round(max(4.0, w * sw), 1), round(max(4.0, h * sh), 1)]


def place(rng, size, width, height, taken):
    lo, hi = {"s": (30, 90), "m": (70, 180), "l": (150, 380)}[size]
    for _ in range(60):
        w = rng.uniform(lo, hi)
        h = rng.uniform(lo, hi) * rng.uniform(0.7, 1.3)
        w, h = min(w, width - 2), min(h, height - 2)
        x, y = rng.uniform(0, width - w), rng.uniform(0, height - h)
        box = [x, y, w, h]
        if all(iou(box, t) < 0.1 for t in taken):
            return [round(v, 1) for v in box]
    return [round(v, 1) for v in box]


def iou(a, b):
    ix = max(0.0, min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1]))
    inter = ix * iy
    union = a[2] * a[3] + b[2] * b[3] - inter
    return inter / union if union > 0 else 0.0


WRONG_COLOUR = {"red": "orange", "blue": "purple", "white": "grey", "green": "blue", "yellow": "orange",
                "black": "grey", "brown": "red", "grey": "silver", "silver": "grey", "pink": "red"}


def object_regions(rng, name, inst, box, landmark, landmark_attr):
    """2-5 overlapping proposals of one physical object; every attribute of the
    instance is mentioned at least once, with partial and disjoint mentions."""
    n = rng.choice([2, 2, 3, 3, 4, 5])
    keys = list(inst.keys())
    mentions = []
    for _ in range(n):
        m = {k: inst[k] for k in keys if rng.random() < 0.55}
        mentions.append(m)
    for k in keys:  # Coverage: each attribute in at least one caption.
        if not any(k in m for m in mentions):
            rng.choice(mentions)[k] = inst[k]
    regions = []
    colour_mentions = sum("colour" in m for m in mentions)
    for m in mentions:
        m = dict(m)
        # The captioner is wrong now and then, while another caption keeps the truth.
        if ("colour" in m and colour_mentions > 1 and rng.random() < 0.04 and
                m["colour"] in WRONG_COLOUR):
            colour_mentions -= 1
            m["colour"] = WRONG_COLOUR[m["colour"]]
        b = jitter(rng, box, rng.uniform(0.04, 0.15))
        regions.append({"box": b, "caption": caption_for(rng, name, m, landmark, landmark_attr),
                        "score": round(rng.gauss(4.0, 2.5), 3)})
    return regions


# ---------------------------------------------------------------------------
# Scenes and items.

CONFIGS = ["single-plain", "single-attr", "single-attr", "multi-distinct", "multi-same", "multi-none",
           "multi-partial"]


def make_scene(rng, scene_type, index):
    spec = SCENES[scene_type]
    width, height = rng.choice([(640, 480), (800, 600), (1024, 768)])
    present = []
    for name in rng.sample(spec["objects"], len(spec["objects"])):
        if len(present) < rng.randint(8, 11) and not any(related(name, p) for p in present):
            present.append(name)
    truth = {}
    taken = []
    regions = []
    for name in present:
        config = rng.choice(CONFIGS)
        instances = make_instances(rng, name, config)
        truth[name] = instances
        for inst in instances:
            box = place(rng, OBJECTS[name]["size"], width, height, taken)
            taken.append(box)
            landmark = rng.choice(spec["landmarks"])
            lattr = rng.choice(LANDMARK_ATTR.get(landmark, [""])) if rng.random() < 0.3 else ""
            for r in object_regions(rng, name, inst, box, landmark, lattr):
                r["type"] = name  # Removed before writing.
                regions.append(r)
    # Objects first; if their proposals alone pass the 90-region budget (minus room
    # for background and hallucinations), drop whole object types, never single
    # captions (each ground-truth attribute must stay visible in some caption).
    while len(regions) > 76:
        name = present.pop()
        del truth[name]
        regions = [r for r in regions if r["type"] != name]
    for text in rng.sample(spec["background"], min(len(spec["background"]), rng.randint(6, 10))):
        w, h = rng.uniform(100, width * 0.9), rng.uniform(80, height * 0.7)
        regions.append({"box": [round(rng.uniform(0, width - w), 1), round(rng.uniform(0, height - h), 1),
                                round(w, 1), round(h, 1)],
                        "caption": text, "score": round(rng.gauss(2.5, 2.0), 3)})
    # Hallucinations: small regions naming objects that are not there.
    absent = [o for o in OBJECTS if not any(related(o, p) for p in present)]
    hallucinated = rng.sample(absent, rng.randint(1, 3))
    for name in hallucinated:
        w = rng.uniform(20, 80)
        attrs = {k: rng.choice(OBJECTS[name][k]) for k in kinds_of(name)[:1]} if rng.random() < 0.5 else {}
        regions.append({"box": [round(rng.uniform(0, width - w), 1), round(rng.uniform(0, height - w), 1),
                                round(w, 1), round(w * rng.uniform(0.6, 1.4), 1)],
                        "caption": caption_for(rng, name, attrs, rng.choice(spec["landmarks"]), ""),
                        "score": round(rng.gauss(-0.5, 1.5), 3)})
    # Pad or trim to 40-90 regions with further background proposals.
    while len(regions) < 40:
        text = rng.choice(spec["background"])
        w, h = rng.uniform(60, width * 0.6), rng.uniform(60, height * 0.5)
        regions.append({"box": [round(rng.uniform(0, width - w), 1), round(rng.uniform(0, height - h), 1),
                                round(w, 1), round(h, 1)], "caption": text, "score": round(rng.gauss(1.0, 2.0), 3)})
    rng.shuffle(regions)
    regions = regions[:90]  # Only background padding can be cut here.
    for r in regions:
        r.pop("type", None)
    not_here = [o for o in absent if not any(related(o, h) for h in hallucinated)]
    return dict(id=f"{scene_type.replace(' ', '-')}-{index:02d}", type=scene_type, width=width,
                height=height, truth=truth, regions=regions, absent=not_here)


def argument_options(rng, scene):
    """(state, object name, arg attrs, absent?) for the asks that this scene supports."""
    options = []
    for name, instances in scene["truth"].items():
        obj = OBJECTS[name]
        asks = [[]]
        for k in kinds_of(name):
            values = set(obj[k])
            seen = {i[k] for i in instances if k in i}
            for v in sorted(seen):
                asks.append([(k, v)])
            unseen = sorted(values - seen)
            if unseen:
                asks.append([(k, rng.choice(unseen))])
        for ask in asks:
            options.append((gold_state(instances, ask), name, ask))
    for name in rng.sample(scene["absent"], 3):
        k = kinds_of(name)
        ask = [] if rng.random() < 0.5 or not k else [(k[0], rng.choice(OBJECTS[name][k[0]]))]
        options.append(("NF", name, ask))
    return options


def render_argument(rng, name, ask, role):
    noun = rng.choice(OBJECTS[name]["say"])
    words = attr_phrase(dict(ask))
    det = rng.choice(["the", "the", "the", "a"]) if role != "goal" else "the"
    return " ".join([det] + words + [noun])


def compatible_tasks(name):
    obj = OBJECTS[name]
    tasks = ["bringing", "taking", "placing", "searching"] if obj["size"] != "l" else ["searching"]
    if obj.get("device"):
        tasks.append("change_state")
    if obj.get("check"):
        tasks.append("check_state")
    if obj.get("big"):
        tasks.append("motion")
    return tasks


def make_item(rng, scene, state, name, ask, task, letter):
    role, templates = TASKS[task]
    arg = render_argument(rng, name, ask, role)
    template = rng.choice(templates)
    spec = SCENES[scene["type"]]
    fill = dict(room=scene["type"], lm=rng.choice([l for l in spec["landmarks"] if l != "floor"]),
                st=rng.choice(OBJECTS[name].get("check", ["on"])))
    instruction = template.format(a=arg, **fill)
    if role == "goal":
        # The goal span includes its preposition(s): "go next to the sofa" -> "next to the sofa".
        prep = template.split("{a}")[0].split()
        keep = 2 if prep[-2:] == ["next", "to"] else 1
        arg = " ".join(prep[-keep:] + [arg])
    if rng.random() < 0.3:
        instruction = instruction[0].upper() + instruction[1:]
    if rng.random() < 0.25:
        instruction += " ."
    return {"id": f"{scene['id']}-{letter}", "instruction": instruction, "task": task, "argument": arg,
            "role": role, "state": state, "split": "val" if scene["index"] % SPLIT_EVERY == 0 else "test",
            "image": {"width": scene["width"], "height": scene["height"]}, "regions": scene["regions"]}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", default="data/grounding/dev.jsonl")
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--scenes", type=int, default=50)
    parser.add_argument("--items_per_scene", type=int, default=7)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    scene_types = list(SCENES)
    state_count = {s: 0 for s in STATES}
    task_count = {t: 0 for t in TASKS}
    items = []
    for index in range(args.scenes):
        scene_type = scene_types[index % len(scene_types)]
        scene = make_scene(rng, scene_type, index // len(scene_types) + 1)
        scene["index"] = index
        options = argument_options(rng, scene)
        used = set()
        for slot in range(args.items_per_scene):
            # The least-filled state this scene can still give, then its least-filled task.
            by_state = {}
            for opt in options:
                if (opt[1], tuple(opt[2])) not in used:
                    by_state.setdefault(opt[0], []).append(opt)
            if not by_state:
                break
            state = min(by_state, key=lambda s: (state_count[s], STATES.index(s)))
            state_, name, ask = rng.choice(by_state[state])
            used.add((name, tuple(ask)))
            tasks = compatible_tasks(name)
            task = min(tasks, key=lambda t: (task_count[t], rng.random()))
            state_count[state] += 1
            task_count[task] += 1
            items.append(make_item(rng, scene, state, name, ask, task, "abcdefghijklmnop"[slot]))
    with open(args.out, "w") as out:
        for item in items:
            out.write(json.dumps(item) + "\n")
    n_regions = sorted(len(i["regions"]) for i in items)
    print(f"{len(items)} items, {args.scenes} scenes, regions {n_regions[0]}-{n_regions[-1]}")
    print("states", state_count)
    print("tasks", task_count)
    print("val", sum(i["split"] == "val" for i in items), "test", sum(i["split"] == "test" for i in items))


if __name__ == "__main__":
    main()
