"""Generated region captions in the style of dense-captioning datasets (people,
animals, streets, nature, vehicles): the phenomena GUIDELINES.md lists for real
captions ("Real captions" table), written from the guidelines with our own
word lists and templates, never from any caption file. Used by generate.py
with its own random generator, so the other generated files do not change.

Labels follow GUIDELINES.md: what a person wears, has or holds is `attribute`;
objects of other verbs and a person "with" the object are `spatial_landmark`;
parts are `object` with the whole as `spatial_landmark`; group nouns, counts,
participles after the noun, actions and picture meta-phrases are `other`;
position words used as the location are `spatial_landmark`.
"""

O, A, LM, OT = "object", "attribute", "spatial_landmark", "other"

PERSONS = ["man", "woman", "boy", "girl", "person", "lady", "guy", "child", "kid",
           "player", "skier", "surfer", "skateboarder", "tennis player", "rider",
           "baseball player", "batter", "catcher", "police officer", "worker",
           "chef", "waiter", "customer", "pedestrian", "tourist", "biker",
           "young man", "teenager", "toddler", "baby", "gentleman", "mother",
           "father", "student", "soldier", "cyclist", "jogger", "fisherman"]
PERSONS_PL = ["men", "women", "people", "boys", "girls", "children", "kids",
              "players", "tourists", "skiers", "surfers", "pedestrians",
              "ladies", "students", "riders"]
PERSON_DESC = ["young", "old", "older", "elderly", "little", "tall", "short",
               "blonde", "bald", "balding", "smiling", "bearded", "skinny",
               "heavy", "dark haired", "red haired", "gray haired", "asian",
               "happy", "middle aged", "teenage", "small"]
CLOTHES = ["shirt", "t-shirt", "jacket", "coat", "hat", "cap", "helmet", "jeans",
           "pants", "shorts", "dress", "skirt", "sweater", "hoodie", "vest",
           "shoes", "sneakers", "boots", "glasses", "sunglasses", "scarf",
           "gloves", "tie", "suit", "uniform", "backpack", "apron", "wetsuit",
           "swimsuit", "top", "tank top", "baseball cap", "jersey", "blouse",
           "sweatshirt", "visor", "beanie", "socks", "sandals", "bandana",
           "goggles", "wristband", "necklace", "bracelet", "watch", "earrings",
           "polo shirt", "ski jacket", "raincoat", "cardigan", "headband",
           "trousers", "overalls", "belt", "outfit", "costume", "mask"]
BODY = [("hair", ["long", "short", "brown", "blonde", "black", "curly", "gray",
                  "red", "dark", "white"]),
        ("beard", ["gray", "long", "black", "white", "short"]),
        ("mustache", ["black", "gray", "thick"]),
        ("tattoo", ["large", "black", "small"]),
        ("ponytail", ["long", "blonde", "brown"]),
        ("bangs", ["short", "dark"])]
HELD = ["umbrella", "bag", "phone", "cell phone", "racket", "tennis racket",
        "bat", "baseball bat", "frisbee", "kite", "surfboard", "skateboard",
        "leash", "camera", "cup", "bottle", "purse", "handbag", "briefcase",
        "ski poles", "remote", "controller", "glove", "baseball glove",
        "suitcase", "shopping bag", "flowers", "sign", "towel", "paddle",
        "drink", "coffee cup", "plate", "box", "newspaper", "map"]
WEAR_LINKS = ["wearing", "wearing", "wearing", "in", "in", "in", "in", "wears", "with",
              "with", "has", "dressed in", "has on"]
CLOTHES_ATTR = ["red", "white", "black", "blue", "green", "yellow", "gray", "grey",
                "brown", "orange", "pink", "purple", "dark", "light blue", "dark blue",
                "striped", "plaid", "floral", "long sleeved", "short sleeved", "denim",
                "leather", "black and white", "red and white", "white and blue", "wool",
                "knit", "bright", "colorful", "checkered", "tight", "baggy", "large"]
HOLD_LINKS = ["holding", "holding", "holds", "carrying", "carries", "with",
              "holding up", "has"]
# Verbs whose object is a second thing the subject is related to (landmark).
ACT_VERBS = [("riding", ["horse", "bike", "bicycle", "motorcycle", "skateboard",
                         "wave", "elephant", "bus", "surfboard", "scooter"]),
             ("reading", ["book", "newspaper", "magazine", "menu", "sign"]),
             ("pushing", ["stroller", "cart", "bike", "wheelchair", "shopping cart"]),
             ("pulling", ["cart", "suitcase", "wagon", "sled", "rope"]),
             ("looking at", ["phone", "map", "menu", "camera", "screen", "sky",
                             "laptop", "window"]),
             ("watching", ["game", "tv", "ocean", "match", "birds"]),
             ("using", ["laptop", "phone", "computer", "cell phone", "camera"]),
             ("crossing", ["street", "road", "bridge", "crosswalk", "river"]),
             ("throwing", ["frisbee", "ball", "baseball", "stick"]),
             ("catching", ["frisbee", "ball", "wave"]),
             ("feeding", ["giraffe", "horse", "birds", "ducks", "elephant"]),
             ("petting", ["dog", "cat", "horse", "goat"]),
             ("eating", ["sandwich", "pizza", "hot dog", "banana", "donut", "apple",
                         "ice cream", "grass", "leaves", "hay", "cake"]),
             ("drinking", ["coffee", "water", "wine", "beer", "tea"]),
             ("playing", ["tennis", "baseball", "frisbee", "soccer", "guitar",
                          "video games"]),
             ("flying", ["kite", "plane"]),
             ("hitting", ["ball", "tennis ball", "baseball"]),
             ("facing", ["camera", "street", "ocean", "wall", "crowd"]),
             ("walking", ["dog", "horse"]),
             ("talking on", ["phone", "cell phone"]),
             ("sitting on", ["bench", "chair", "couch", "bed", "wall", "grass",
                             "steps", "curb", "rock", "horse", "motorcycle"]),
             ("standing on", ["sidewalk", "beach", "platform", "skateboard",
                              "surfboard", "snow", "grass", "corner", "street"]),
             ("walking on", ["sidewalk", "beach", "street", "road", "path",
                             "bridge", "grass", "snow", "sand"]),
             ("leaning on", ["wall", "railing", "fence", "car", "pole"]),
             ("standing next to", ["car", "bus", "train", "man", "woman", "fence",
                                   "horse", "pole", "bike"])]
ANIMALS = ["dog", "horse", "cow", "elephant", "giraffe", "zebra", "sheep", "cat",
           "bird", "duck", "bear", "goat", "pigeon", "seagull", "puppy", "calf",
           "pony", "lamb", "bull", "polar bear", "teddy bear"]
ANIMALS_PL = ["dogs", "horses", "cows", "elephants", "giraffes", "zebras",
              "sheep", "birds", "ducks", "bears", "goats", "pigeons", "seagulls"]
ANIMAL_ATTR = ["brown", "white", "black", "gray", "spotted", "striped", "large",
               "small", "baby", "adult", "young", "tall", "fluffy", "black and white",
               "brown and white", "furry", "wet", "sleeping"]
THINGS = ["car", "truck", "bus", "bike", "bicycle", "motorcycle", "van", "taxi",
          "train", "boat", "plane", "airplane", "street sign", "stop sign",
          "traffic light", "street light", "street lamp", "lamp post", "pole",
          "fire hydrant", "bench", "building", "house", "tower", "clock tower",
          "window", "door", "fence", "tree", "bush", "umbrella", "sign", "kite",
          "clock", "flag", "parking meter", "trash can", "bus stop", "awning",
          "balcony", "chimney", "roof", "statue", "fountain", "bridge", "boat",
          "sailboat", "tent", "chair", "table", "planter", "flower pot", "vase",
          "pizza", "sandwich", "plate", "bowl", "cup", "glass", "bottle", "laptop",
          "computer", "keyboard", "mouse", "lamp", "pillow", "couch", "bed",
          "surfboard", "skateboard", "frisbee", "ball", "tennis racket", "kite",
          "suitcase", "backpack", "motorbike", "scooter", "cart", "wagon",
          "palm tree", "pine tree", "street", "road", "sidewalk", "crosswalk",
          "light pole", "power line", "mailbox", "newspaper box", "license plate",
          "headlight", "tail light", "windshield", "mirror", "railing", "steps",
          "staircase", "doorway", "archway", "column", "pillar", "wall", "curb",
          "banner", "poster", "billboard", "shelf", "counter", "cabinet", "sink",
          "toilet", "oven", "microwave", "refrigerator", "napkin", "fork",
          "knife", "spoon", "tray", "cake", "donut", "banana", "apple", "orange",
          "broccoli", "carrot", "hot dog", "onion", "tomato", "pepper", "bread"]
THING_ATTR = ["red", "white", "black", "blue", "green", "yellow", "gray", "grey",
              "brown", "orange", "silver", "pink", "purple", "dark", "tall", "large",
              "small", "big", "little", "old", "new", "wooden", "metal", "glass",
              "plastic", "brick", "stone", "concrete", "round", "square", "long",
              "short", "empty", "open", "closed", "parked", "white and blue",
              "red and white", "black and white", "dark blue", "light blue",
              "bright", "colorful", "dirty", "clean", "rusty", "shiny", "wet",
              "tiled", "paved", "striped", "empty", "lit", "broken", "leafy",
              "bare", "green and white", "yellow and black", "fluffy", "wide",
              "narrow", "huge", "tiny"]
COLOURS = {"red", "white", "black", "blue", "green", "yellow", "gray", "grey", "brown",
           "orange", "silver", "pink", "purple"}
# Predicate adjectives ("the bus is red").
PRED_ATTR = ["red", "white", "black", "blue", "green", "yellow", "gray", "grey",
             "brown", "orange", "silver", "pink", "purple", "tall", "large", "small",
             "big", "short", "long", "old", "new", "wooden", "metal", "empty", "open",
             "closed", "wet", "dirty", "clean", "round", "square", "bright", "dark",
             "shiny", "rusty", "white and blue", "black and white", "striped", "cloudy",
             "clear", "calm", "colorful", "huge", "tiny", "full", "broken"]
# Places and things objects are located against.
GROUND = ["road", "street", "sidewalk", "grass", "field", "beach", "sand",
          "snow", "water", "ground", "floor", "dirt", "pavement", "track",
          "court", "tennis court", "parking lot", "runway", "lawn", "hill",
          "slope", "path", "platform", "table", "counter", "shelf", "plate",
          "desk", "bench", "wall", "pole", "building", "fence", "roof", "tree",
          "car", "truck", "bus", "train", "window", "ocean", "lake", "river",
          "mountain", "sky", "city street", "dirt road"]
GROUND_MOD = ["green", "white", "tall", "dry", "brown", "wet", "busy", "empty",
              "wooden", "red", "brick", "large", "small", "blue", "snowy",
              "sandy", "gray", "dark", "old", "paved", "clear", "cloudy"]
RELATIONS = ["on", "on", "in", "in", "near", "next to", "behind", "in front of",
             "on top of", "under", "beside", "by", "along", "across", "above",
             "against", "at", "over", "on the side of", "in the middle of",
             "at the edge of", "on the edge of", "to the left of", "to the right of",
             "close to", "outside", "inside", "around"]
PARTICIPLES = ["parked", "standing", "sitting", "lying", "hanging", "leaning",
               "growing", "driving", "flying", "floating", "walking", "running",
               "mounted", "resting", "covered", "stopped", "moving", "placed",
               "laying", "perched", "grazing", "reflected", "painted"]
NATURE = [("clouds", ["white", "gray", "dark", "fluffy", "thin"], ["sky"]),
          ("sky", ["blue", "clear", "cloudy", "gray", "dark", "bright"], None),
          ("grass", ["green", "tall", "dry", "brown", "short"], ["field", "ground", "yard"]),
          ("leaves", ["green", "yellow", "brown", "dead", "orange"], ["tree", "ground", "branch"]),
          ("water", ["blue", "calm", "choppy", "clear", "dark", "murky"], ["lake", "river", "ocean"]),
          ("waves", ["white", "small", "large", "crashing"], ["ocean", "water", "sea"]),
          ("snow", ["white", "fresh", "deep", "powdery"], ["ground", "mountain", "hill", "roof"]),
          ("sand", ["brown", "white", "wet", "tan"], ["beach", "shore"]),
          ("trees", ["green", "tall", "bare", "leafy", "distant"], ["background", "distance", "park"]),
          ("mountains", ["snowy", "distant", "tall", "rocky"], ["background", "distance"]),
          ("rocks", ["large", "gray", "small", "wet"], ["water", "ground", "shore", "beach"]),
          ("shadow", ["dark", "long", "black"], ["ground", "road", "grass", "wall", "sidewalk"])]
BACKGROUND = ["background", "distance", "foreground", "front", "back", "left",
              "right", "middle", "corner", "center"]
PARTS = [("wheel", ["car", "bus", "truck", "bike", "motorcycle", "train", "cart"]),
         ("tire", ["car", "truck", "bus", "bike", "motorcycle"]),
         ("headlight", ["car", "bus", "truck", "motorcycle", "train"]),
         ("window", ["building", "car", "bus", "house", "train", "truck"]),
         ("door", ["car", "building", "house", "bus", "truck", "train", "refrigerator"]),
         ("roof", ["building", "house", "car", "bus", "train"]),
         ("windshield", ["car", "bus", "truck", "train"]),
         ("license plate", ["car", "truck", "bus", "motorcycle"]),
         ("leg", ["horse", "zebra", "giraffe", "elephant", "dog", "man", "table", "chair"]),
         ("tail", ["cat", "dog", "horse", "zebra", "giraffe", "plane", "cow"]),
         ("ear", ["elephant", "dog", "cat", "horse", "giraffe", "zebra", "bear"]),
         ("head", ["man", "woman", "dog", "giraffe", "horse", "boy", "bird"]),
         ("hand", ["man", "woman", "boy", "girl", "player"]),
         ("arm", ["man", "woman", "girl", "boy", "player"]),
         ("face", ["man", "woman", "girl", "dog", "cat", "clock"]),
         ("trunk", ["elephant", "tree"]),
         ("branch", ["tree"]),
         ("mane", ["horse", "zebra", "lion"]),
         ("handle", ["bike", "umbrella", "door", "suitcase", "knife", "cup"]),
         ("seat", ["bike", "motorcycle", "chair", "bus", "toilet"]),
         ("screen", ["laptop", "phone", "computer", "tv", "monitor"]),
         ("sleeve", ["shirt", "jacket", "sweater"]),
         ("collar", ["shirt", "dog", "jacket"]),
         ("crust", ["pizza", "bread", "pie"]),
         ("hand", ["clock"]), ("spokes", ["wheel", "bike"]),
         ("wing", ["plane", "bird", "airplane"]), ("nose", ["plane", "dog", "man"]),
         ("hood", ["car", "truck", "jacket"]), ("bumper", ["car", "truck", "bus"])]
PART_POS = ["front", "back", "rear", "left", "right", "side", "top", "bottom",
            "front left", "back right", "upper", "lower"]
GROUPS = [("group of", PERSONS_PL + ["trees", "birds", "cows", "buildings"]),
          ("row of", ["cars", "trees", "windows", "chairs", "houses", "bikes",
                      "motorcycles", "bushes", "boats", "lights"]),
          ("herd of", ["zebras", "elephants", "cows", "sheep", "giraffes", "horses"]),
          ("flock of", ["birds", "sheep", "pigeons", "seagulls"]),
          ("line of", ["cars", "trees", "people", "buses", "taxis"]),
          ("pile of", ["rocks", "snow", "leaves", "books", "bricks"]),
          ("bunch of", ["bananas", "flowers", "grapes", "balloons", "people"]),
          ("stack of", ["plates", "books", "boxes", "papers", "tires"]),
          ("couple of", PERSONS_PL + ["cars", "boats"]),
          ("crowd of", ["people", "spectators", "fans"]),
          ("pair of", ["shoes", "skis", "scissors", "glasses", "jeans", "boots"]),
          ("slice of", ["pizza", "cake", "bread", "lemon", "tomato"]),
          ("piece of", ["cake", "pizza", "paper", "wood", "bread", "broccoli"])]
NUMBERS = ["two", "three", "four", "five", "several", "many", "some", "2", "3",
           "a few", "lots of", "a lot of", "multiple", "numerous"]
SIGN_TEXT = ["stop", "one way", "no parking", "exit", "open", "walk", "sale",
             "bus stop", "main st", "5th ave", "speed limit 30", "caution",
             "welcome", "do not enter", "yield", "police", "taxi", "pizza",
             "hotel", "park", "30", "route 66"]
# Noun compounds (a kind of thing; "the sign is stop" makes no sense).
COMPOUNDS = ["stop sign", "street sign", "traffic light", "street light", "fire hydrant",
             "parking meter", "tennis racket", "baseball cap", "cell phone", "license plate",
             "police car", "school bus", "fire truck", "pickup truck", "bus stop",
             "tennis court", "baseball field", "palm tree", "light pole", "lamp post",
             "power lines", "clock tower", "parking lot", "dining table", "coffee cup",
             "wine glass", "water bottle", "patio umbrella", "patio table", "picnic table",
             "restaurant sign", "shop window", "store front", "door frame",
             "window sill", "flower pot", "flower bed", "tree trunk", "tree branch",
             "traffic cone", "utility pole", "phone booth", "trash bin", "garbage can",
             "recycling bin", "delivery truck", "box truck", "sports car", "race car",
             "passenger train", "train station", "train tracks", "railroad tracks",
             "bike rack", "bike lane", "side mirror", "rear window", "tail light",
             "steering wheel", "car door", "truck bed", "ski lift", "ski slope",
             "surf board", "beach umbrella", "shopping cart", "shopping bag",
             "hand bag", "back pack", "table cloth", "place mat", "paper towel",
             "cutting board", "coffee table", "book shelf", "computer monitor",
             "computer screen", "desk lamp", "office chair", "folding chair",
             "high chair", "bar stool", "pizza box", "pizza slice", "hot dog bun",
             "ice cream cone", "apple tree", "teddy bear", "toilet seat", "shower curtain",
             "chalk board", "white board", "name tag", "price tag", "road sign",
             "speed limit sign", "crosswalk sign", "walk signal", "neon sign",
             "street corner", "apartment building", "office building", "parking garage",
             "hotel room", "kitchen counter", "sink faucet", "soap dispenser",
             "baseball bat", "baseball glove", "soccer ball", "tennis ball",
             "kite string", "dog collar", "horse saddle", "bird feeder", "cow bell",
             "station wagon", "motor scooter", "bus driver", "tour bus", "double decker bus"]

PLURAL = {"man": "men", "woman": "women", "person": "people", "child": "children",
          "bus": "buses", "glass": "glasses", "sheep": "sheep", "leaf": "leaves",
          "bench": "benches", "box": "boxes", "knife": "knives", "shelf": "shelves",
          "lady": "ladies", "baby": "babies", "pony": "ponies", "taxi": "taxis",
          "sandwich": "sandwiches", "tomato": "tomatoes", "calf": "calves",
          "couch": "couches", "pillow": "pillows", "glasses": "glasses",
          "jeans": "jeans", "shorts": "shorts", "pants": "pants"}


def plural(noun):
    words = noun.split()
    head = words[-1]
    if head in PLURAL:
        p = PLURAL[head]
    elif head.endswith(("s", "x", "ch", "sh")):
        p = head + "es"
    elif head.endswith("y") and head[-2:-1] not in "aeiou":
        p = head[:-1] + "ies"
    else:
        p = head + "s"
    return " ".join(words[:-1] + [p])


def article(word):
    return "an" if word[0] in "aeiou" and not word.startswith(("uni", "one")) else "a"


def is_plural(noun):
    return noun.split()[-1] in ("jeans", "shorts", "pants", "glasses", "sunglasses",
                                "shoes", "sneakers", "boots", "gloves", "socks",
                                "sandals", "goggles", "earrings", "trousers",
                                "overalls", "ski poles", "flowers", "bangs")


def typo(rng, w):
    """One swap, drop, doubled letter or vowel slip inside the word."""
    i = rng.randrange(1, len(w) - 1)
    op = rng.random()
    if op < 0.3:
        return w[:i] + w[i + 1] + w[i] + w[i + 2:]
    if op < 0.55:
        return w[:i] + w[i + 1:]
    if op < 0.75:
        return w[:i] + w[i] + w[i:]
    vowels = "aeiou"
    j = next((k for k in range(i, len(w)) if w[k] in vowels), None)
    if j is None:
        return w[:i] + w[i] + w[i:]
    return w[:j] + vowels[(vowels.index(w[j]) + 1) % 5] + w[j + 1:]


class Caption:
    def __init__(self, tokenize):
        self.tokenize = tokenize
        self.tokens, self.labels = [], []

    def add(self, text, label):
        for t in self.tokenize(text):
            self.tokens.append(t)
            self.labels.append(label)
        return self

    def item(self):
        return {"tokens": self.tokens, "labels": self.labels}


class Gen:
    """Caption templates over one random generator."""

    def __init__(self, rng, tokenize):
        self.rng = rng
        self.tokenize = tokenize

    def det(self, first, plural_form=False, p=0.75):
        """Article or nothing (captions drop articles often)."""
        r = self.rng.random()
        if plural_form:
            return self.rng.choice(["the", "", "", "some"]) if r < 0.6 else ""
        if r > p:
            return ""
        return article(first) if self.rng.random() < 0.65 else "the"

    def np(self, c, noun, label, attrs=(), attr_label=None, p_attr=0.5,
           plural_form=False, det_p=0.75, n_max=2):
        """(det) (attributes) noun; attributes take `attr_label` (A for the
        described thing, LM for a landmark's modifiers)."""
        rng = self.rng
        chosen = []
        if attrs and rng.random() < p_attr:
            k = 1 if rng.random() < 0.75 or n_max < 2 else 2
            chosen = rng.sample(list(attrs), min(k, len(attrs)))
        surface = plural(noun) if plural_form else noun
        d = self.det(chosen[0] if chosen else surface, plural_form or is_plural(noun), det_p)
        if d:
            c.add(d, OT)
        for a in chosen:
            c.add(a, attr_label or A)
        c.add(surface, label)
        return chosen

    def landmark(self, c, nouns=GROUND, mods=GROUND_MOD, p_mod=0.25):
        self.np(c, self.rng.choice(nouns), LM, mods, LM, p_attr=p_mod, det_p=0.8, n_max=1)

    def person(self, c, p_plural=0.15):
        rng = self.rng
        if rng.random() < p_plural:
            if rng.random() < 0.4:
                c.add(rng.choice(NUMBERS[:8]), OT)
            elif rng.random() < 0.5:
                c.add("the", OT)
            if rng.random() < 0.3:
                c.add(rng.choice(PERSON_DESC), A)
            c.add(rng.choice(PERSONS_PL), O)
            return
        self.np(c, rng.choice(PERSONS), O, PERSON_DESC, A, p_attr=0.3, n_max=1)

    def worn(self, c, clothes_only=False):
        """One worn / held / body feature after a linking word, all `attribute`
        except determiners."""
        rng = self.rng
        r = rng.random()
        if r < 0.65 or clothes_only:
            noun = rng.choice(CLOTHES)
            self.np(c, noun, A, CLOTHES_ATTR, A, p_attr=0.7, det_p=0.7)
        elif r < 0.85:
            noun, mods = rng.choice(BODY)
            self.np(c, noun, A, mods, A, p_attr=0.8, det_p=0.4)
        else:
            self.np(c, rng.choice(HELD), A, THING_ATTR[:16], A, p_attr=0.5)

    # ---- templates ----

    def t_person_wearing(self, c):
        rng = self.rng
        self.person(c)
        link = rng.choice(WEAR_LINKS)
        c.add(link, OT)
        clothes_only = link in ("dressed in", "has on", "wearing", "wears", "in")
        self.worn(c, clothes_only)
        if rng.random() < 0.3:
            c.add(rng.choice(["and", "and", ","]), OT)
            self.worn(c, clothes_only)
        if c.tokens[-1] not in ("on",) and rng.random() < 0.3:
            c.add(rng.choice(["standing", "sitting", "walking", "", ""]) or "standing", OT)
            c.add(rng.choice(["on", "in", "near", "next to", "by", "in front of"]), OT)
            self.landmark(c)

    def t_person_holding(self, c):
        rng = self.rng
        self.person(c, p_plural=0.05)
        c.add(rng.choice(HOLD_LINKS), OT)
        self.np(c, rng.choice(HELD), A, THING_ATTR[:16], A, p_attr=0.5)
        if rng.random() < 0.2:
            prep, pron, where = rng.choice([("in", "his", "hand"), ("in", "her", "hand"),
                                            ("over", "his", "head"), ("over", "her", "shoulder"),
                                            ("in", "both", "hands"), ("under", "his", "arm")])
            c.add(prep, OT).add(pron, OT).add(where, A)
        elif rng.random() < 0.25:
            c.add(rng.choice(["on", "in", "near"]), OT)
            self.landmark(c)

    def t_person_act(self, c):
        rng = self.rng
        if rng.random() < 0.2:
            self.np(c, rng.choice(ANIMALS), O, ANIMAL_ATTR, A, p_attr=0.3)
        else:
            self.person(c)
        if rng.random() < 0.15:
            c.add(rng.choice(["is", "is"]), OT)
        verb, objs = rng.choice(ACT_VERBS)
        c.add(verb, OT)
        self.np(c, rng.choice(objs), LM, GROUND_MOD[:12], LM, p_attr=0.2, det_p=0.8, n_max=1)
        if rng.random() < 0.2:
            c.add(rng.choice(["on", "in", "near", "at"]), OT)
            self.landmark(c)

    def t_worn_region(self, c):
        """The clothing or body part is the region: object; wearer landmark."""
        rng = self.rng
        r = rng.random()
        noun = rng.choice(CLOTHES + ["hair", "beard", "hand", "arm", "face", "head"])
        wearer = rng.choice(PERSONS + ANIMALS[:4])
        if r < 0.4:
            self.np(c, noun, O, THING_ATTR[:14], A, p_attr=0.7)
            c.add(rng.choice(["on", "on", "of", "worn by"]), OT)
            self.np(c, wearer, LM, PERSON_DESC[:6], LM, p_attr=0.2, det_p=0.85)
        elif r < 0.75:  # possessive
            c.add(rng.choice(["the", "a", ""]) or "the", OT)
            c.add(wearer, LM)
            c.add("'s", OT)
            if rng.random() < 0.5:
                c.add(rng.choice(THING_ATTR[:14]), A)
            c.add(noun, O)
        else:
            self.np(c, noun, O, THING_ATTR[:14], A, p_attr=0.7)
            c.add(rng.choice(["the", "a", "that the"]), OT)
            c.add(wearer, LM)
            c.add(rng.choice(["is wearing", "has on", "is holding", "wears"]), OT)

    def t_part(self, c):
        rng = self.rng
        part, wholes = rng.choice(PARTS)
        whole = rng.choice(wholes)
        pos = rng.choice(PART_POS) if rng.random() < 0.35 and part in (
            "wheel", "tire", "headlight", "window", "door", "leg", "seat", "bumper", "wing",
            "ear", "hand", "arm", "paw") else ""
        r = rng.random()
        if r < 0.55:
            c.add(rng.choice(["the", "a", "the", ""]) or "the", OT)
            if rng.random() < 0.25:
                c.add(rng.choice(THING_ATTR[:12]), A)
            if pos:
                c.add(pos, O)
            c.add(part, O)
            c.add("of", OT)
            self.np(c, whole, LM, THING_ATTR[:14], LM, p_attr=0.25, det_p=0.85, n_max=1)
        else:
            c.add(rng.choice(["the", "a", ""]), OT)
            if rng.random() < 0.25:
                c.add(rng.choice(THING_ATTR[:12]), LM)
            c.add(whole, LM)
            c.add("'s", OT)
            if pos:
                c.add(pos, O)
            c.add(part, O)

    def t_group(self, c):
        rng = self.rng
        g, members = rng.choice(GROUPS)
        c.add(rng.choice(["a", "a", "the", ""]), OT)
        if rng.random() < 0.2:
            c.add(rng.choice(["large", "small", "long", "big"]), A)
        c.add(g, OT)
        if rng.random() < 0.3:
            c.add(rng.choice(THING_ATTR[:16]), A)
        c.add(rng.choice(members), O)
        if rng.random() < 0.5:
            if rng.random() < 0.4:
                c.add(rng.choice(PARTICIPLES), OT)
            c.add(rng.choice(RELATIONS[:14]), OT)
            self.landmark(c)

    def t_count(self, c):
        rng = self.rng
        c.add(rng.choice(NUMBERS), OT)
        if rng.random() < 0.35:
            c.add(rng.choice(THING_ATTR + ANIMAL_ATTR[:6]), A)
        c.add(rng.choice(ANIMALS_PL + PERSONS_PL + [plural(t) for t in THINGS[:40]]), O)
        if rng.random() < 0.6:
            if rng.random() < 0.4:
                c.add(rng.choice(PARTICIPLES), OT)
            c.add(rng.choice(RELATIONS[:14]), OT)
            self.landmark(c)

    def t_thing_rel(self, c):
        rng = self.rng
        if rng.random() < 0.2:
            self.np(c, rng.choice(ANIMALS), O, ANIMAL_ATTR, A, p_attr=0.5)
        else:
            self.np(c, rng.choice(THINGS), O, THING_ATTR, A, p_attr=0.6)
        if rng.random() < 0.35:
            c.add(rng.choice(["parked", "sitting", "standing", "hanging", "leaning",
                              "lying", "resting", "placed", "mounted", "that is", "is"]
                             if c.labels[-1] == O and c.tokens[-1] not in ANIMALS else
                             ["standing", "walking", "grazing", "lying", "running",
                              "sitting", "that is", "is"]), OT)
        c.add(rng.choice(RELATIONS), OT)
        self.landmark(c)
        if rng.random() < 0.15:
            c.add(rng.choice(["in", "near", "of", "on"]), OT)
            self.landmark(c)

    def t_background(self, c):
        rng = self.rng
        pl = rng.random() < 0.5
        noun = rng.choice(THINGS + ANIMALS)
        self.np(c, noun, O, THING_ATTR, A, p_attr=0.4, plural_form=pl)
        pos = rng.choice(BACKGROUND)
        prep = {"left": ["on the", "to the"], "right": ["on the", "to the"],
                "middle": ["in the"], "center": ["in the"], "corner": ["in the"],
                "back": ["in the", "at the"], "front": ["in the", "at the"]
                }.get(pos, ["in the", "in the"])
        c.add(rng.choice(prep) if rng.random() < 0.9 else "in", OT)
        if pos in ("left", "right") and rng.random() < 0.2:
            c.add(rng.choice(["far"]), LM)
        c.add(pos, LM)
        if rng.random() < 0.2:
            c.add(rng.choice(["of the photo", "of the picture", "of the image"]), OT)

    def t_nature(self, c):
        rng = self.rng
        noun, mods, places = rng.choice(NATURE)
        k = rng.random()
        if rng.random() < 0.7:
            c.add(rng.choice(mods), A)
        c.add(noun, O)
        if places and k < 0.75:
            prep = rng.choice(["in", "in", "on", "in the"]) if places[0] != "background" else "in the"
            if prep == "in the":
                c.add("in", OT).add("the", OT)
            else:
                c.add(prep, OT)
                if rng.random() < 0.6:
                    c.add("the", OT)
            if places[0] not in ("background",) and rng.random() < 0.4:
                c.add(rng.choice(["blue", "clear", "green", "white", "dark", "wide"]), LM)
            c.add(rng.choice(places), LM)
        elif k < 0.9:
            c.add("is" if noun in ("sky", "grass", "water", "snow", "sand", "shadow")
                  else "are", OT)
            c.add(rng.choice(mods), A)

    def t_meta(self, c):
        rng = self.rng
        r = rng.random()
        if r < 0.4:
            c.add(rng.choice(["there is", "there is", "this is"]), OT)
            self.np(c, rng.choice(THINGS + ANIMALS), O, THING_ATTR, A, p_attr=0.5,
                    det_p=1.1)
            if rng.random() < 0.6:
                where = rng.choice(["in the picture", "in the photo", "in the image",
                                    "on", "near"])
                c.add(where, OT)
                if where in ("on", "near"):
                    self.landmark(c, p_mod=0)
        elif r < 0.65:
            c.add("there are", OT)
            if rng.random() < 0.5:
                c.add(rng.choice(NUMBERS[:6]), OT)
            c.add(rng.choice(ANIMALS_PL + PERSONS_PL + [plural(t) for t in THINGS[:30]]), O)
            where = rng.choice(["in the picture", "in the photo", "on", "in"])
            c.add(where, OT)
            if where in ("on", "in"):
                self.landmark(c, p_mod=0)
        else:
            c.add(rng.choice(["a close up of", "a picture of", "a view of", "an image of",
                              "a photo of"]), OT)
            self.np(c, rng.choice(THINGS + ANIMALS), O, THING_ATTR, A, p_attr=0.5,
                    det_p=1.1)

    def t_sign(self, c):
        rng = self.rng
        text = rng.choice(SIGN_TEXT)
        r = rng.random()
        sign = rng.choice(["sign", "sign", "street sign", "banner", "billboard", "board",
                           "poster"])
        self.np(c, sign, O, ["red", "white", "green", "blue", "yellow", "large", "small",
                             "metal", "wooden"], A, p_attr=0.5, det_p=0.8)
        if r < 0.5:
            c.add(rng.choice(["that says", "says", "reads", "that reads", "saying"]), OT)
            c.add(text, A)
        elif r < 0.8:
            c.add(rng.choice(["with", "with", "has"]), OT)
            c.add(rng.choice(["white", "black", "red", "yellow", "green"]), A)
            if rng.random() < 0.3:
                c.add("and", A)
                c.add(rng.choice(["blue", "red", "white", "orange"]), A)
            c.add(rng.choice(["letters", "writing", "text", "lettering", "words",
                              "numbers", "arrow"]), A)
        else:
            c.add(rng.choice(["on", "on", "attached to", "hanging from", "on top of"]), OT)
            self.landmark(c, ["pole", "wall", "building", "post", "fence", "door",
                              "window", "street light"])

    def t_predicate(self, c):
        rng = self.rng
        noun = rng.choice(THINGS + ANIMALS + ["sky", "grass", "water", "snow"])
        pl = rng.random() < 0.25
        c.add(rng.choice(["the", "the", "", "this"]) if not pl else rng.choice(["the", ""]),
              OT)
        c.add(plural(noun) if pl else noun, O)
        c.add("are" if pl else "is", OT)
        r = rng.random()
        if r < 0.15:
            c.add(rng.choice(["very", "really"]), OT)
        a1 = rng.choice(PRED_ATTR)
        if r > 0.85:
            c.add(rng.choice(["color", "colored", "colour"]), OT)
        c.add(a1, A)
        if rng.random() < 0.25:
            a2 = rng.choice(PRED_ATTR)
            # Two colours are one attribute ("red and white", GUIDELINES.md).
            c.add("and", A if a1 in COLOURS and a2 in COLOURS else OT)
            c.add(a2, A)
        elif rng.random() < 0.1:
            c.add(rng.choice(["in color", "in colour"]), OT)

    def t_made(self, c):
        rng = self.rng
        self.np(c, rng.choice(THINGS + ["wall", "path", "floor", "field", "plate",
                                        "glass", "cup", "bowl"]), O,
                THING_ATTR[:14], A, p_attr=0.3)
        if rng.random() < 0.3:
            c.add("is", OT)
        c.add(rng.choice(["made of", "covered with", "covered in", "filled with",
                          "full of", "topped with"]), OT)
        if rng.random() < 0.3:
            c.add(rng.choice(["white", "green", "red", "brown", "dark"]), A)
        c.add(rng.choice(["bricks", "stone", "wood", "snow", "grass", "water", "leaves",
                          "food", "cheese", "vegetables", "sauce", "flowers", "ice",
                          "sand", "graffiti", "dirt", "juice", "tomatoes"]), A)

    def t_colour_list(self, c):
        rng = self.rng
        cols = rng.sample(["red", "white", "blue", "yellow", "green", "black", "orange",
                           "gray", "silver", "brown", "pink"], rng.choice([2, 2, 3]))
        c.add(rng.choice(["a", "the", ""]), OT)
        for i, col in enumerate(cols):
            if i > 0:
                c.add("and" if i == len(cols) - 1 else ",", A)
            c.add(col, A)
        c.add(rng.choice(THINGS[:60]), O)
        if rng.random() < 0.4:
            c.add(rng.choice(RELATIONS[:10]), OT)
            self.landmark(c)

    def t_several(self, c):
        rng = self.rng
        things = rng.sample(THINGS[:70] + ANIMALS[:6], rng.choice([2, 2, 3]))
        for i, t in enumerate(things):
            if i > 0:
                c.add("and" if i == len(things) - 1 else ",", OT)
            self.np(c, t, O, THING_ATTR[:20], A, p_attr=0.3, det_p=0.6, n_max=1,
                    plural_form=rng.random() < 0.4)
        if rng.random() < 0.4:
            c.add(rng.choice(RELATIONS[:10]), OT)
            self.landmark(c)

    def t_company(self, c):
        """A person or animal "with" another: landmark (company)."""
        rng = self.rng
        self.person(c, p_plural=0.1)
        c.add("with", OT)
        c.add(rng.choice(["a", "the", "her", "his", ""]), OT)
        c.add(rng.choice(["dog", "child", "horse", "baby", "friend", "kids", "cat",
                          "boy", "girl", "son", "daughter"]), LM)

    def t_quantity(self, c):
        rng = self.rng
        c.add(rng.choice(["a", "the", ""]), OT)
        if rng.random() < 0.3:
            c.add(rng.choice(["large", "small", "calm", "blue"]), A)
        c.add(rng.choice(["body of", "part of", "view of", "side of", "edge of",
                          "section of", "patch of"]), OT)
        c.add(rng.choice(["a", "the", ""]), OT)
        c.add(rng.choice(["water", "road", "fence", "building", "sidewalk", "grass",
                          "wall", "field", "sky", "train", "table", "street"]), O)

    def t_thing_has(self, c):
        """A thing "with" / "has" a feature: the feature is `attribute`."""
        rng = self.rng
        thing, feats = rng.choice([
            ("chair", ["wheels", "arms", "cushion", "legs"]),
            ("bus", ["stripe", "windows", "sign", "lights", "doors"]),
            ("building", ["windows", "balconies", "roof", "columns", "awning", "door"]),
            ("car", ["lights", "wheels", "roof rack", "dent", "sticker"]),
            ("truck", ["logo", "ladder", "trailer", "wheels"]),
            ("house", ["chimney", "porch", "windows", "roof"]),
            ("tree", ["leaves", "branches", "flowers", "fruit"]),
            ("shirt", ["buttons", "collar", "logo", "pocket", "stripes"]),
            ("pizza", ["cheese", "toppings", "pepperoni", "olives", "crust"]),
            ("plate", ["food", "rim", "design", "crumbs"]),
            ("giraffe", ["spots", "horns", "mane"]), ("zebra", ["stripes", "mane"]),
            ("table", ["legs", "tablecloth", "drawer", "top"]),
            ("clock", ["numbers", "hands", "roman numerals", "face"]),
            ("laptop", ["keyboard", "screen", "sticker"]),
            ("boat", ["sail", "motor", "flag", "name"]),
            ("cake", ["frosting", "candles", "sprinkles"]),
            ("fence", ["posts", "gate", "wire"])])
        self.np(c, thing, O, THING_ATTR[:20], A, p_attr=0.35)
        c.add(rng.choice(["has", "has", "with", "with", "that has", "have"]
                         if not thing.endswith("s") else ["with", "has"]), OT)
        d = rng.choice(["a", "", "", "the", "many", "two", "some"])
        feat = rng.choice(feats)
        if d in ("a",) and feat.endswith("s"):
            d = ""
        if d:
            c.add(d, OT)
        if rng.random() < 0.5:
            c.add(rng.choice(THING_ATTR[:20]), A)
        c.add(feat, A)
        if rng.random() < 0.2:
            c.add(rng.choice(["on it", "on top", "on the side"]), OT)

    def t_state_on(self, c):
        """Switchable things: "on" / "off" after the copula is a state."""
        rng = self.rng
        noun = rng.choice(["light", "lights", "lamp", "tv", "screen", "headlights",
                           "street light", "computer", "monitor", "sign", "oven"])
        c.add(rng.choice(["the", "", "a"]) if not noun.endswith("s") else
              rng.choice(["the", ""]), OT)
        c.add(noun, O)
        c.add("are" if noun.endswith("s") else "is", OT)
        c.add(rng.choice(["on", "off", "on", "turned on", "switched off", "lit"]), A)

    def t_compound(self, c):
        """Noun compounds: every word `object`."""
        rng = self.rng
        comp = rng.choice(COMPOUNDS)
        pl = rng.random() < 0.25
        self.np(c, comp, O, THING_ATTR, A, p_attr=0.5, plural_form=pl)
        if rng.random() < 0.6:
            if rng.random() < 0.3:
                c.add(rng.choice(["parked", "sitting", "standing", "hanging", "that is"]), OT)
            c.add(rng.choice(RELATIONS), OT)
            self.landmark(c, GROUND + COMPOUNDS[:30])

    def t_is_action(self, c):
        """A passive or progressive after the copula is an action: `other`."""
        rng = self.rng
        noun = rng.choice(THINGS[:60] + ANIMALS[:10])
        self.np(c, noun, O, THING_ATTR, A, p_attr=0.4)
        c.add(rng.choice(["is", "is", "has been", "was"]), OT)
        c.add(rng.choice(["parked", "placed", "mounted", "hanging", "leaning", "hung",
                          "sitting", "standing", "lying", "stopped", "attached",
                          "displayed", "shown", "located", "seen", "reflected",
                          "driving", "moving", "resting", "waiting", "floating"]), OT)
        if rng.random() < 0.8:
            c.add(rng.choice(RELATIONS), OT)
            self.landmark(c)

    def t_colored(self, c):
        """ "<colour> colored <thing>": both words `attribute`; adjectives in a
        list joined by a comma keep the comma `other` unless they are colours."""
        rng = self.rng
        c.add(rng.choice(["a", "the", ""]), OT)
        if rng.random() < 0.5:
            c.add(rng.choice(sorted(COLOURS)), A)
            c.add(rng.choice(["colored", "coloured", "colored", "-colored"]).lstrip("-"), A)
        else:
            c.add(rng.choice(["colorful", "large", "small", "old", "tall", "long", "shiny",
                              "round", "wooden"]), A)
            c.add(",", OT)
            c.add(rng.choice(["rectangular", "square", "round", "metal", "old", "white",
                              "modern", "flat"]), A)
        c.add(rng.choice(THINGS), O)
        if rng.random() < 0.4:
            c.add(rng.choice(RELATIONS[:12]), OT)
            self.landmark(c)

    def t_in_vessel(self, c):
        """Contents in a vessel whose name is also a material ("water in a glass"):
        the vessel is the landmark noun."""
        rng = self.rng
        if rng.random() < 0.4:
            c.add(rng.choice(["red", "clear", "white", "brown", "cold", "hot", "dark"]), A)
        c.add(rng.choice(["water", "wine", "liquid", "ice", "juice", "milk", "beer",
                          "coffee", "soda", "flowers", "straw", "spoon", "sauce"]), O)
        c.add(rng.choice(["in", "in", "inside", "on top of", "next to", "behind"]), OT)
        c.add(rng.choice(["a", "the", ""]), OT)
        if rng.random() < 0.2:
            c.add(rng.choice(["clear", "tall", "small", "empty"]), LM)
        c.add(rng.choice(["glass", "glass", "cup", "paper cup", "jar", "plastic cup",
                          "bowl", "metal bowl", "wooden box", "tin", "paper bag"]), LM)

    def t_material(self, c):
        """A material noun before the head is a property ("the wall is brick"):
        `attribute` (GUIDELINES.md, material noun modifiers)."""
        rng = self.rng
        mat = rng.choice(["brick", "stone", "concrete", "wood", "metal", "glass", "marble",
                          "granite", "steel", "iron", "wicker", "leather", "plastic",
                          "paper", "tile", "bamboo", "clay", "ceramic", "rubber", "canvas",
                          "cotton", "wool", "denim", "gravel", "aluminum", "chrome",
                          "tin", "cardboard", "straw", "rope", "wire", "copper"])
        c.add(rng.choice(["a", "the", "", ""]), OT)
        if rng.random() < 0.3:
            c.add(rng.choice(THING_ATTR[:24]), A)
        c.add(mat, A)
        c.add(rng.choice(["wall", "building", "fence", "bench", "table", "chair", "path",
                          "road", "floor", "steps", "pole", "bridge", "column", "bowl",
                          "vase", "basket", "bag", "box", "roof", "sign", "railing",
                          "pot", "cup", "plate", "tower", "house", "chimney", "door"]), O)
        if rng.random() < 0.5:
            c.add(rng.choice(RELATIONS), OT)
            self.landmark(c)

    def t_parked(self, c):
        """A participle before the noun is a state attribute."""
        rng = self.rng
        c.add(rng.choice(["a", "the", ""]), OT)
        if rng.random() < 0.4:
            c.add(rng.choice(THING_ATTR[:12]), A)
        state, nouns = rng.choice([
            ("parked", ["car", "truck", "bus", "van", "taxi", "bike", "motorcycle", "cars"]),
            ("painted", ["wall", "fence", "door", "sign", "line", "lines", "bench"]),
            ("broken", ["window", "fence", "bottle", "chair", "glass", "branch"]),
            ("folded", ["napkin", "towel", "umbrella", "chair", "paper"]),
            ("sliced", ["pizza", "tomato", "bread", "apple", "orange", "cake", "carrots"]),
            ("potted", ["plant", "plants", "tree", "flowers"]),
            ("closed", ["door", "window", "umbrella", "laptop", "shop"]),
            ("lit", ["lamp", "street light", "candle", "sign", "window"]),
            ("grilled", ["sandwich", "chicken", "vegetables"]),
            ("stacked", ["plates", "chairs", "boxes", "books"]),
            ("fenced", ["field", "yard", "area"]), ("paved", ["road", "path", "street"]),
            ("wrapped", ["sandwich", "gift", "box"]), ("melted", ["cheese", "snow"])])
        c.add(state, A)
        c.add(rng.choice(nouns), O)
        if rng.random() < 0.5:
            c.add(rng.choice(RELATIONS[:12]), OT)
            self.landmark(c)

    def generate(self):
        rng = self.rng
        templates = [
            (self.t_person_wearing, 18), (self.t_person_holding, 6),
            (self.t_person_act, 9), (self.t_worn_region, 6), (self.t_part, 9),
            (self.t_group, 5), (self.t_count, 5), (self.t_thing_rel, 16),
            (self.t_background, 5), (self.t_nature, 6), (self.t_meta, 4),
            (self.t_sign, 4), (self.t_predicate, 6), (self.t_made, 3),
            (self.t_colour_list, 2), (self.t_several, 3), (self.t_company, 2),
            (self.t_quantity, 2), (self.t_parked, 3), (self.t_thing_has, 5),
            (self.t_state_on, 1), (self.t_compound, 8), (self.t_is_action, 4),
            (self.t_colored, 3), (self.t_in_vessel, 2), (self.t_material, 4)]
        total = sum(w for _, w in templates)
        x = rng.random() * total
        for fn, w in templates:
            x -= w
            if x < 0:
                break
        c = Caption(self.tokenize)
        fn(c)
        if rng.random() < 0.06:  # a typing mistake in one content word, same label
            slots = [i for i, (t, l) in enumerate(zip(c.tokens, c.labels))
                     if l != OT and len(t) > 3 and t.isalpha()]
            if slots:
                i = rng.choice(slots)
                c.tokens[i] = typo(rng, c.tokens[i])
        return c.item()
